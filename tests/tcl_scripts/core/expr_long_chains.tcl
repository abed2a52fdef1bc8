# long operator chains and deep nesting compile without recursion (issue 18)
puts [expr [join [lrepeat 3000 1] +]]
puts [expr [join [lrepeat 300 2] *]/[join [lrepeat 299 2] *]]
puts [catch {expr [join [lrepeat 3000 2] **]} m]; puts $m
puts [expr [string repeat ( 500]1[string repeat ) 500]]
puts [expr [string repeat - 501]1]
puts [expr [string repeat ! 501]1]
puts [expr [string repeat ~ 300]5]
puts [expr [string repeat {1?} 300]1[string repeat {:1} 300]]
puts [expr [string repeat {0?1:} 300]7]
puts [expr [join [lrepeat 100 {1 && 0 || 1 < 2 && "a" eq "a" && 3 in {1 3}}] &&]]
puts [expr [join [lrepeat 100 {max(1,2,3)}] +]]
set x 5
puts [expr [join [lrepeat 200 {$x}] -]]
puts [expr [join [lrepeat 200 {$x*2}] +]/2.0]
puts [expr [string repeat {abs(} 100]-1[string repeat ) 100]]
puts [list [catch {expr [string repeat {sqrt(} 100]-1[string repeat ) 100]} m] $m]
proc p {} {set y 3; expr [join [lrepeat 100 {$y}] +]}
puts [p]
puts [expr "1 + 1 + [join [lrepeat 100 1] +] > 3 ? {yes} : {no}"]
if [join [lrepeat 100 1] &&] {puts ok}
puts [expr [join [lrepeat 100 {[set x]}] +]]
puts [list [catch {expr [join [lrepeat 100 1] +]+} m] $m]
puts [list [catch {expr [join [lrepeat 100 {1 0}] +]} m] $m]
