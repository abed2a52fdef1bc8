proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set path [file join [pwd] tmp_chan.txt]
set f [open $path w]
t gets $f
t read $f
close $f
set f [open $path r]
t puts $f x
t flush $f
close $f
t close $f
t gets $f
t read nosuch
t eof nosuch
t tell nosuch
t open [file join [pwd] no_such_dir x.txt]
t open $path bogus
t open $path {RDONLY FOO}
t open $path {CREAT}
t open
t gets
t read
t read a b c
t close
t flush
t eof
t tell
t read $path -1
t fconfigure
t fconfigure nosuch
file delete $path
