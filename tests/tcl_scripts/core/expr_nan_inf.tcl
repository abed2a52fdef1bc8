puts [expr {Inf}] [expr {-Inf}] [expr {Inf + 1}]
puts [expr {1 / Inf}]
catch {expr {Inf - Inf}} m; puts $m
catch {expr {Inf * 0}} m; puts $m
puts [expr {Inf > 1e308}]
puts [expr {double("inf")}]
