# expression trees compiled to one Python function (rqs.tcl.expr_gen): values, errors, shimmering
proc t {} {
  set i 7; set s abc; set x 2.5; set z 0
  puts [expr {$i % 3 == 1}]
  puts [expr {($i * 7919) % 100003}]
  puts [expr {$x * 2 + $i}]
  puts [expr {$i > 3 && $x < 3}]
  puts [expr {$i > 30 || $x < 3}]
  puts [expr {!($i > 3) + 1}]
  puts [expr {-$i * 2}]
  puts [expr {$s eq "abc" && $i == 7}]
  puts [catch {expr {$s + 1 * $i}} m]; puts $m
  puts [catch {expr {$i % $z + 1}} m]; puts $m
  puts [catch {expr {$i / 0 + 1}} m]; puts $m
  puts [expr {$i / 2 - 1}]
  puts [expr {-7 / 2 + $i - $i}]
  puts [expr {2**70 * $i + 1}]
  puts [expr {$i * 1.0 / 3 + 1}]
  if {$i % 3 == 1 && $x > 2} {puts yes}
  puts [expr {!$z || $i}]
  puts [catch {expr {$s && $i > 1}} m]; puts $m
  set y 010
  puts [expr {$y + 1 * 2}]
  puts [expr {"0x10" + $i * 1}]
  puts [expr {[string length $s] * 2 + $i}]
  puts [expr {$i & 3 | 8 ^ $i}]
  puts [expr {$i < 10 ? $i * 2 + 1 : 0}]
  puts [catch {expr {$nope + 1 * 2}} m]; puts $m; puts $::errorInfo
}
t
