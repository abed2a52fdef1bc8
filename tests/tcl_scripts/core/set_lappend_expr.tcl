# set v [expr ...] and lappend v [expr ...]: the command calls the expression itself (compile_vars)
proc p {} {
  set x [expr {3 * 4 + 1}]
  set i 5
  set y [expr {$i * 2 + $x}]
  lappend l [expr {$i % 3}] 
  lappend l [expr {$i / 2.0}]
  set m $l
  lappend l [expr {$y - 1}]
  puts [list $x $y $l $m]
  catch {set z [expr {$i / 0}]} r; puts "$r | $::errorInfo"
  catch {lappend l [expr {$nope + 1}]} r; puts "$r | $::errorInfo"
  array set a {1 2}
  catch {set a [expr {1 + 1}]} r; puts "$r | $::errorInfo"
  set s "a b \{c"
  catch {lappend s [expr {1 + 1}]} r; puts "$r | $::errorInfo"
  trace add variable t write {apply {args {puts "w $args"}}}
  set t [expr {$i + 1}]
  lappend t [expr {$i + 2}]
  puts $t
  set q [expr {"abc"}]
  puts $q
  set r [expr {0x10}]
  puts [list $r [expr {$r + 1}]]
}
p
