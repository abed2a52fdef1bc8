catch break m o; puts $m; puts [dict get $o -code]
catch continue m; puts $m
catch {break x} m; puts $m
proc p {} { break }
catch p m; puts $m
