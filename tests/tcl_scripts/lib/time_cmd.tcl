set r [time {expr {1+1}} 100]
puts [lindex $r 1]
puts [lrange $r 1 end]
puts [string is double [lindex $r 0]]
set r [time {after 1}]
puts [expr {[lindex $r 0] >= 1000}]
set i 0
puts [lrange [time {incr i} 3] 1 end]
puts $i
catch {time {error inner}} m
puts $m
catch {time} m
puts $m
