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
# the loop compiled to source (loop_gen): if body `incr v ?K?` done in place
proc gen1 {} {
  set n "00"
  for {set i 0} {$i < 12} {incr i} { if {$i % 3 == 0} { incr n 2 } }
  set m x
  catch {for {set i 0} {$i < 12} {incr i} { if {$i % 3 == 1} { incr m } }} r
  puts "$r | $::errorInfo"
  for {set i 0} {$i < 5} {incr i} { if {$i % 2 == 0} { incr fresh } }
  trace add variable n write {apply {{a b c} {puts "write $a [uplevel 1 set $a]"}}}
  for {set i 0} {$i < 6} {incr i} { if {$i % 3 == 0} { incr n } }
  for {set i 0} {$i < 6} {incr i 2} { if {$i % 4 == 0 && $i > -1} { incr q -1 } }
  set s 0
  for {set i 0} {$i < 6} {incr i} { if {$i % 2 == 0 || $s > 100} { append s , } }
  for {set i 0} {$i < 6} {incr i} { if {$i * 2 == 4} { set i 10 } }
  puts "i $i"
  for {set i 0} {$i < 6} {incr i} { if {$i * 2 == 4} { set i x } }
  return [list $n $fresh $q $s]
}
catch gen1 r; puts "$r | $::errorInfo"
proc gen2 {} {
  for {set i 0} {$i < 6} {incr i} { if {$i % 2 == 1} { break } }
  puts "b $i"
  for {set i 0} {$i < 6} {incr i} { if {$i % 2 == 1} { return "ret $i" } }
}
puts [gen2]
proc gen3 {} {
  for {set i 0} {$i < 6} {incr i} { if {$i % 2 + $x} { incr n } }
}
catch gen3 r; puts "$r | $::errorInfo"
proc gen4 {} {
  set n 0
  for {set i 0} {$i < 6} {incr i} { if {$i % 2 == 1} { incr n [expr {1/0}] } }
}
catch gen4 r; puts "$r | $::errorInfo"
proc gen5 {} {
  set n 0
  for {set i 0} {$i < 4} {incr i} { if {$i % 4 == 1} { incr n; rename incr incr0; proc incr {v args} {puts "my incr $v"; uplevel 1 [list incr0 $v {*}$args]} } }
  rename incr {}
  rename incr0 incr
  return $n
}
puts [gen5]
proc h {} {
  for {set i 0} {$i < 3} {incr i} {
    if {$i == 1} {rename if {}; proc if args {puts "myif $args"}}
  }
}
h
if 1 2
rename if {}
