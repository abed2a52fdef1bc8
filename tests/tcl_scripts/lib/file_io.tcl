proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set dir [file join [pwd] tmp_file_io]
file delete -force $dir
file mkdir $dir
set f [open [file join $dir a.txt] w]
puts $f "line one"
puts $f "line two"
puts -nonewline $f "line three"
close $f
set f [open [file join $dir a.txt]]
puts [gets $f]
puts [gets $f line]
puts $line
puts [eof $f]
puts [gets $f]
puts [eof $f]
puts [gets $f x]
puts <$x>
close $f
set f [open [file join $dir a.txt] r]
puts [read $f]
close $f
set f [open [file join $dir a.txt]]
puts [read $f 4]
puts [read -nonewline $f]
close $f
set f [open [file join $dir a.txt] a]
puts $f "\nappended"
close $f
set f [open [file join $dir a.txt]]
set n 0
while {[gets $f l] >= 0} { incr n; puts "$n: $l" }
close $f
puts [file size [file join $dir a.txt]]
file delete -force $dir
puts [file exists $dir]
