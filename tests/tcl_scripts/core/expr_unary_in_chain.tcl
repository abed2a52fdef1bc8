# unary + ~ ! - inside an expression of several operators (compiled to one Python function by expr_gen): each its own operator (issue 18)
set a 1; set b 2; set c 3
foreach e {{$a++$b} {$a+$b++$c} {$a+$b+$c++$a+$b} {$a+$b+~$c+$a} {$a+$b+!$c+$a} {$a*-$b+$c} {$a+$b- -$c} {$a+$b++"4"} {$a+$b+~"x"}} {puts "$e -> [catch {expr $e} m] $m"}
proc q {a b c} {list [expr {$a+$b++$c}] [expr {$a+$b+~$c}] [expr {$a-$b+!$c}] [expr {-$a+$b*+$c}]}
puts [q 1 2 3]
proc r {a b c d e} {expr {$a+$b+$c++$d+$e}}
puts [r 1 2 3 4 5]
