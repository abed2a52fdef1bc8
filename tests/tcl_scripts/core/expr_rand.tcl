puts [expr {srand(42)}]
puts [expr {rand()}]
puts [expr {rand()}]
expr {srand(7)}
set a [expr {rand()}]
expr {srand(7)}
puts [expr {$a == rand()}]
set ok 1
for {set i 0} {$i < 100} {incr i} { set r [expr {rand()}]; if {$r <= 0 || $r >= 1} { set ok 0 } }
puts $ok
