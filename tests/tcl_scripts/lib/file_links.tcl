set d [file join [pwd] tmp_links]
file delete -force $d
file mkdir $d
set target [file join $d target.txt]
set f [open $target w]; puts $f data; close $f
set link [file join $d link.txt]
file link -symbolic $link $target
puts [file type $link]
puts [file readlink $link]
puts [file isfile $link]
file lstat $link st
puts $st(type)
catch {file readlink $target} m
puts [string map [list $d D] $m]
file delete -force $d
