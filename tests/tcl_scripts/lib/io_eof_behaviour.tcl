set path [file join [pwd] tmp_eof.txt]
set f [open $path w]
puts $f "only"
close $f
set f [open $path]
puts [eof $f]
puts [gets $f]
puts [eof $f]
puts [gets $f]
puts [eof $f]
seek $f 0
puts [eof $f]
puts [read $f 2]
puts [eof $f]
puts [read $f 100]
puts [eof $f]
close $f
set f [open $path w]
close $f
set f [open $path]
set g1 [gets $f]
set e1 [eof $f]
set g2 [gets $f x]
puts [list $g1 $e1 $g2 $x]
close $f
file delete $path
