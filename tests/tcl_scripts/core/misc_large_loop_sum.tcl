set s 0
for {set i 0} {$i < 20000} {incr i} { incr s $i }
puts $s
proc p {} { set s 0; for {set i 0} {$i < 20000} {incr i} { incr s $i }; return $s }
puts [p]
