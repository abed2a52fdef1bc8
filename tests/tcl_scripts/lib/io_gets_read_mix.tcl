set path [file join [pwd] tmp_mix.txt]
set f [open $path w]
puts $f "first"
puts $f "second"
puts $f ""
puts $f "fourth"
close $f
set f [open $path]
puts [gets $f]
puts [read $f 3]
puts [gets $f]
puts [gets $f x]:$x
puts [read $f]
puts [eof $f]
close $f
set f [open $path r]
set lines 0
foreach l [split [read -nonewline $f] \n] { incr lines }
close $f
puts $lines
file delete $path
