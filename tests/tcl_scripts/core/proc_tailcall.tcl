proc a {x} { tailcall b [expr {$x + 1}] }
proc b {x} { return "b got $x, level [info level]" }
puts [a 1]
catch {tailcall puts x} m; puts $m
proc count {n acc} { if {$n == 0} { return $acc }; tailcall count [expr {$n-1}] [expr {$acc+$n}] }
puts [count 2000 0]
