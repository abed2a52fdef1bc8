for {set i 0} {$i < 5} {incr i} { if {$i % 2} continue; puts $i }
set j 0
for {} {$j < 3} {incr j} { continue }
puts $j
