proc r {n} { r [expr {$n + 1}] }
catch {r 0} m
puts $m
proc count {} { global depth; incr depth; count }
set depth 0
catch count
puts [expr {$depth > 500 && $depth <= 1000}]
