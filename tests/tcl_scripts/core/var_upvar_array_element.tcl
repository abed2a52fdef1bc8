proc p {} { upvar 1 a(k) v; set v 5; incr v; return $v }
puts [p]
puts $a(k)
proc q {} { upvar a(z) w; info exists w }
puts [q]
proc r {} { upvar a(k) w; unset w }
r
puts [info exists a(k)]
array set b {x 1}
proc s {} { upvar b(x) e; append e 2; lappend e 3 }
puts [s]
puts $b(x)
