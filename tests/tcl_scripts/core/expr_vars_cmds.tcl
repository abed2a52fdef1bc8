set a 3; set b 4
puts [expr {$a * $b}]
puts [expr $a * $b]
puts [expr {[llength {1 2 3}] + $a}]
set arr(x) 10
puts [expr {$arr(x) / 2}]
puts [expr {"$a$b" + 1}]
set op +
catch {expr {1 $op 2}} m; puts $m
puts [expr "1 $op 2"]
puts [expr {{5} + 1}]
