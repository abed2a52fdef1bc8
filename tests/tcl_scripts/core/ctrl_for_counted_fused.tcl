# counted for loops with a multi-command body or a body that is one if (compile_control._for_counted)
proc a {} {
  set n 0
  for {set i 0} {$i < 10} {incr i} {
    if {$i % 3 == 0} { incr n }
  }
  return $n
}
puts [a]
proc b {} {
  for {set i 0} {$i < 10} {incr i} {
    if {$i % 3 == 2} { error "boom $i" }
  }
}
catch b m; puts $m; puts $::errorInfo
proc c {} {
  for {set i 0} {$i < 10} {incr i} {
    if {$i % 3 == 2 + $nope} { incr n }
  }
}
catch c m; puts $m; puts $::errorInfo
proc d {} {
  set s ""
  for {set i 0} {$i < 10} {incr i} {
    if {$i == 4} continue
    if {$i == 7} break
    append s $i
    if {$i > 100} {return x}
  }
  for {set i 0} {$i < 5} {incr i} {
    if {$i == 3} {return "ret $s"}
  }
}
puts [d]
proc e {} {
  set l {}
  for {set i 0} {$i < 6} {incr i} {
    set t [string map {a b c d} "abc$i"]
    lappend l $t
    if {$i == 3} { set i 4 }
    if {$i == 4} { set i foo }
  }
  return $l
}
catch e m; puts $m; puts $::errorInfo
proc f {} {
  array set a {}
  for {set i 0} {$i < 20} {incr i} { incr a([expr {$i % 4}]) }
  for {set i 0} {$i < 20} {incr i} { dict incr d [expr {$i % 5}] }
  catch {incr a([expr {$i / 0}])} m; puts $m; puts $::errorInfo
  catch {dict incr d [expr {$i % 0}]} m; puts $m; puts $::errorInfo
  return [list [lsort [array get a]] $d]
}
puts [f]
proc g {} {
  for {set i 0} {$i < 3} {incr i} {
    if {$i == 1} {error foo}
    puts $i
  }
}
catch g m; puts $m; puts $::errorInfo
proc h {} {
  for {set i 0} {$i < 3} {incr i} {
    if {$i == 1} {rename if {}; proc if args {puts "myif $args"}}
  }
}
h
if 1 2
rename if {}
