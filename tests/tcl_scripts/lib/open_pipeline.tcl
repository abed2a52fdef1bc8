set f [open "|echo hello world" r]
puts [gets $f]
puts [eof $f]
puts [gets $f]
puts [eof $f]
close $f
set f [open "|cat" r+]
puts $f "abc"
flush $f
close $f w
puts [gets $f]
close $f
set f [open "|sh -c {exit 3}"]
catch {close $f} m o
puts $m
puts [lindex [dict get $o -errorcode] 0]
set f [open "|printf {b\na\nc\n} | sort"]
puts [read $f]
close $f
catch {open "|nonexistent_zz_cmd"} m
puts $m
set f [open "|cat" r+]
puts [fconfigure $f]
close $f
