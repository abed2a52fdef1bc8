set path [file join [pwd] tmp_nonl.txt]
set f [open $path w]
puts -nonewline $f "a"
puts -nonewline $f "b"
puts $f "c"
puts $f ""
puts -nonewline $f ""
close $f
puts [file size $path]
set f [open $path]
puts [string map {\n |} [read $f]]
close $f
set f [open $path]
puts [gets $f]
puts [gets $f]
puts [gets $f]
puts [eof $f]
close $f
file delete $path
