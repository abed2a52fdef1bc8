set path [file join [pwd] tmp_names.txt]
set a [open $path w]
set b [open $path r]
puts "$a $b"
close $a
set c [open $path r]
puts $c
close $b
close $c
puts [lsort [file channels std*]]
file delete $path
