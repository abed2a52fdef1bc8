proc p {} { return -code error -errorcode {MY ERR} "custom msg" }
catch p m o
puts $m
puts [dict get $o -errorcode]
puts $::errorInfo
proc q {} { return -code break }
puts [catch q]
proc r {} { return -code continue }
puts [catch r]
proc s {} { return -level 2 up }
proc t {} { s; return notreached }
puts [t]
proc u {} { return -options {-code error -errorcode E} m }
catch u m o; puts "$m [dict get $o -errorcode]"
catch {return -code bogus} m; puts $m
catch {return -level -1} m; puts $m
proc v {} { return -code ok -level 1 fine }
puts [v]
puts [catch {return -code return -level 1 x}]
