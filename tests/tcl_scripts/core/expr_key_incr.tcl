# incr a([expr ...]) and dict incr d [expr ...]: the expression called by the command itself (compile_vars, compile_ensemble)
proc f {} {
  for {set i 0} {$i < 20} {incr i} { incr a([expr {$i % 4}]) }
  for {set i 0} {$i < 20} {incr i} { dict incr d [expr {$i % 5}] }
  for {set i 0} {$i < 6} {incr i} { incr a([expr {$i * 1.5}]) 2 }
  for {set i 0} {$i < 6} {incr i} { dict incr d [expr {$i / 2.0}] 3 }
  catch {incr a([expr {$i / 0}])} m; puts $m; puts $::errorInfo
  catch {dict incr d [expr {$i % 0}]} m; puts $m; puts $::errorInfo
  catch {incr a([expr {$nope}])} m; puts $m; puts $::errorInfo
  set a(x) abc
  catch {incr a([expr {"x"}])} m; puts $m; puts $::errorInfo
  dict set d s abc
  catch {dict incr d [expr {"s"}]} m; puts $m; puts $::errorInfo
  set e $d
  dict incr d [expr {1 + 1}]
  puts [list $e $d]
  set b 5
  catch {incr b([expr {1}])} m; puts $m
  catch {dict incr b [expr {1}]} m; puts $m
  return [list [lsort -dictionary [array get a]] $d]
}
puts [f]
proc g {} {
  set a(1) 1
  trace add variable a write {apply {args {puts "trace $args"}}}
  incr a([expr {2 - 1}])
  set d {}
  trace add variable d write {apply {args {puts "dtrace $args"}}}
  dict incr d [expr {2 - 1}]
  return [list $a(1) $d]
}
puts [g]
