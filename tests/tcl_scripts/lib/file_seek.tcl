proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set path [file join [pwd] tmp_seek.txt]
set f [open $path w+]
puts -nonewline $f "0123456789"
flush $f
t tell $f
t seek $f 0
t read $f 3
t tell $f
t seek $f 2 current
t read $f 2
t seek $f -3 end
t read $f
t eof $f
t seek $f 0 start
t eof $f
t gets $f
t seek $f 0 bogus
t seek $f abc
t seek $f
close $f
file delete $path
