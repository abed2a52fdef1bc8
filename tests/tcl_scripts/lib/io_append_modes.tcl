set path [file join [pwd] tmp_modes.txt]
set f [open $path w]
puts -nonewline $f "abc"
close $f
set f [open $path a]
puts -nonewline $f "def"
close $f
set f [open $path r+]
puts -nonewline $f "X"
close $f
set f [open $path]
puts [read $f]
close $f
set f [open $path w+]
puts $f "new"
seek $f 0
puts [gets $f]
close $f
set f [open $path {WRONLY APPEND}]
puts $f "tail"
close $f
set f [open $path RDONLY]
puts [read $f]
close $f
set f [open $path {RDWR CREAT TRUNC}]
puts [read $f]
close $f
puts [file size $path]
catch {open $path {WRONLY CREAT EXCL}} m
puts $m
file delete $path
