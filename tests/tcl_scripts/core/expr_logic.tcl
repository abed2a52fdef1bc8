puts [expr {1 && 0}] [expr {1 || 0}] [expr {!0}] [expr {!5}] [expr {0 || 0}]
puts [expr {"true" && "yes"}] [expr {"off" || "no"}]
puts [expr {!"true"}]
set x 0
expr {0 && [set x 1]}
puts $x
expr {1 || [set x 2]}
puts $x
puts [expr {1 ? "a" : "b"}] [expr {0 ? "a" : "b"}]
puts [expr {0 ? 1 : 0 ? 2 : 3}]
puts [expr {1 ? 0 ? 10 : 20 : 30}]
catch {expr {"abc" && 1}} m; puts $m
catch {expr {!"abc"}} m; puts $m
puts [expr {2.5 && 1}]
