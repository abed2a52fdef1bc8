set l [list 1 2 3]
puts [expr {[llength $l] * 2}]
set n [lindex $l 1]
puts [expr {$n + 0.5}]
