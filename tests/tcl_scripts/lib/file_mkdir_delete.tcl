set d [file join [pwd] tmp_mkdel]
file delete -force $d
file mkdir $d [file join $d a] [file join $d b c]
puts [lsort [glob -directory $d -tails *]]
file mkdir [file join $d a]
file delete [file join $d a]
puts [file exists [file join $d a]]
catch {file delete [file join $d b]} m
puts [string map [list $d D] $m]
file delete -force -- [file join $d b]
puts [file exists [file join $d b]]
file delete $d
puts [file exists $d]
catch {file delete -bad x} m
puts $m
