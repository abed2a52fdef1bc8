puts [lmap x {1 2 3} { expr {$x * $x} }]
puts [lmap x {1 2 3 4} { if {$x % 2} continue; set x }]
puts [lmap x {1 2 3 4} { if {$x > 2} break; set x }]
puts [lmap {a b} {1 2 3 4} { list $b $a }]
proc p {} { lmap x {a b} { string toupper $x } }
puts [p]
catch {lmap} m; puts $m
