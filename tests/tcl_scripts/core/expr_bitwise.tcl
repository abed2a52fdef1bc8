puts [expr {5 & 3}] [expr {5 | 3}] [expr {5 ^ 3}] [expr {~5}] [expr {~0}]
puts [expr {1 << 4}] [expr {256 >> 3}] [expr {-1 >> 10}] [expr {-256 >> 4}]
puts [expr {-5 & 0xff}] [expr {-1 ^ 5}]
catch {expr {1.5 & 1}} m; puts $m
catch {expr {1 << -1}} m; puts $m
catch {expr {~1.0}} m; puts $m
