proc fill {name n} { upvar $name a; for {set i 0} {$i < $n} {incr i} { set a($i) [expr {$i * $i}] } }
fill sq 5
puts [lsort -integer [array names sq]]
puts $sq(4)
