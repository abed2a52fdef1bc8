set path [file join [pwd] tmp_bin.dat]
set f [open $path wb]
puts -nonewline $f [format %c%c%c%c 0 1 255 10]
close $f
puts [file size $path]
set f [open $path rb]
set data [read $f]
close $f
puts [string length $data]
foreach c [split $data ""] { puts -nonewline "[scan $c %c] " }
puts ""
file delete $path
