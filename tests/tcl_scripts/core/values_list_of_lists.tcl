set m [list [list 1 2] [list 3 4]]
puts $m
puts [lindex $m 1 0]
foreach row $m { puts [join $row ,] }
