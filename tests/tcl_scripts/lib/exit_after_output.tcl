set f [open [file join [pwd] tmp_exit.txt] w]
puts $f data
close $f
file delete [file join [pwd] tmp_exit.txt]
puts -nonewline "partial"
puts stderr "warning"
exit 3
