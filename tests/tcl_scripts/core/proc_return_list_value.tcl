proc p {} { return [list a {b c}] }
set r [p]
puts [llength $r]
puts [lindex $r 1]
proc q {} { list x y }
puts [q]
