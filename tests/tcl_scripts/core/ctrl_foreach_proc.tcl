proc p {l} { set out {}; foreach x $l { lappend out [expr {$x * 2}] }; return $out }
puts [p {1 2 3}]
proc q {} { foreach {a b} {1 2 3 4} { if {$a == 3} { return $b } }; return none }
puts [q]
