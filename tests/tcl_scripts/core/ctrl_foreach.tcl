foreach x {a b c} { puts $x }
foreach {x y} {1 2 3 4 5} { puts "$x:$y" }
foreach x {1 2} y {a b c} { puts "$x$y" }
foreach x {} { puts never }
foreach x {1 2 3 4} { if {$x == 2} continue; if {$x == 4} break; puts $x }
puts [foreach x {1} {}]
set x
catch {foreach} m; puts $m
catch {foreach x} m; puts $m
catch {foreach {} {1} {}} m; puts $m
catch {foreach x "a {b" {}} m; puts $m
foreach {a b} {1 2} {c d} {3 4 5 6} { puts "$a $b $c $d" }
