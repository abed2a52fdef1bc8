proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict incr c x
t dict incr c x
t dict incr c x 10
t dict incr c y -5
t dict incr c x 1.5
t dict incr c x foo
t dict append c s abc
t dict append c s def ghi
t dict append c x !
t dict lappend c l a
t dict lappend c l b {c d}
t dict lappend c l
t set c
set str {a 1 b}
t dict incr str a
t dict incr
set n 0
for {set i 0} {$i < 1000} {incr i} { dict incr cnt [expr {$i % 7}] }
puts $cnt
