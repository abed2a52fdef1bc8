# the result of ?: and of a function call at an expression's root: converted to a number where Tcl's compiler converts it (expr._converts), else passed on as it is
foreach a {0o0123 0x10 " 12 " 012 1e2 abc 1.50 +5 0b11 007 " 0x1f" 1_000 ""} {
  puts "[list $a] -> [list [expr {0 ? 42 : $a}]] [list [expr {1 ? $a : 42}]]"
}
set n NaN
puts [catch {expr {1 ? $n : 0}} m]; puts $m
set a 0.1000000000000000055511151231257827
puts [expr {1 ? $a : 0}]
set b 1e500
puts [catch {expr {1 ? $b : 0}} m]; puts $m
set c -0
puts [expr {1 ? $c : 0}]
set d 0x8000000000000000
puts [expr {1 ? $d : 0}]
set e inf
puts [expr {1 ? $e : 0}]
set i 5
puts [expr {1 ? $i : 0}]
puts [expr {1 ? "0x10" : 0}]
puts [expr {1 ? [set x 012] : 0}]
puts [expr {1 ? {0x10} : 0}]
set c 1; set a 0x10; set z 0
puts [expr {$c ? "0x10" : 0}]
puts [expr {$c ? $a : 0}]
puts [expr {1 ? $a : 0}]
puts [expr {(1) ? $a : 0}]
puts [expr {1 ? (1 ? $a : 0) : 0}]
puts [expr {"1" ? $a : 0}]
puts [expr {!0 ? $a : 0}]
puts [expr {1 > 0 ? $a : 0}]
puts [expr {$c ? 1 ? $a : 0 : 0}]
puts [expr {1 ? $c ? $a : 0 : 0}]
puts [expr {0 ? 0 : $c ? $a : 0}]
puts [expr {$z ? 0 : 1 ? $a : 0}]
puts [expr {1 ? [set a] : 0}]
puts [expr {yes ? $a : 0}]
proc p {} { set a 0x10; expr {1 ? $a : 0} }
puts [p]
set n NaN
puts [catch {expr {$c ? $n : 0}} m]; puts $m
proc p1 {a} { return [expr {$a > 0 ? $a : -$a}] }
proc p2 {a} { expr {$a > 0 ? $a : -$a} }
proc p3 {a} { set r [expr {$a > 0 ? $a : -$a}]; return $r }
proc p4 {a} { expr {1 ? $a : 0} }
proc p5 {} { set a 0x10; expr {$a > 0 ? $a : 0} }
proc p6 {} { set a 0x10; expr {1 ? $a : 0} }
proc p7 {a} { expr {$a ? $a : 0} }
set a 0x10
puts "[p1 0x10] [p2 0x10] [p3 0x10] [p4 0x10] [p5] [p6] [p7 0x10]"
puts [expr {$a > 0 ? $a : 0}]
puts [expr {$a > 0 ? $a : -$a}]
set b 1.50
puts [expr {$b > 0 ? $b : 0}]
puts [expr {1 ? $b : 0}]
proc tcl::mathfunc::f {} {return 0x10}
puts [expr {f()}]
puts [expr {max(0x10)}]
set a 0x10; set c 1
puts [expr {$c ? $a : -$a}]
puts [expr {$c > 0 ? $a : 0}]
puts [expr {$c > 0 ? $a : -$a}]
puts [expr {$c > 0 ? -$a : $a}]
puts [expr {$c > 0 ? f() : -$a}]
puts [expr {$c > 0 ? (1 ? $a : 0) : -$a}]
puts [expr {$c > 0 ? ($c > 0 ? $a : -$a) : 0}]
puts [expr {$c ? ($c > 0 ? $a : -$a) : -$a}]
puts [expr {f() ? $a : -$a}]
puts [expr {!$c ? -$a : $a}]
set n NaN
puts [catch {expr {$c > 0 ? $n : -$n}} m]; puts $m
