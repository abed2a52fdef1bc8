proc t1 {} { set x 1; incr x a }
proc t2 {} { set x a; incr x }
proc t3 {} { if {$undefined > 1} { return 1 } }
proc t4 {} { expr {1 / 0} }
proc t5 {} { while {[incr i] < 3 && "x"} {} }
proc t6 {a} { t6 }
proc t7 {} { set l [list 1 2]; lindex $l x }
proc t8 {} { foreach {a b} {1 2 3} { incr a $b } }
proc t9 {} { for {set i 0} {$i < "q" + 1} {incr i} {} }
proc t10 {} { string repeat a -1; string index abc x }
foreach t {t1 t2 t3 t4 t5 t6 t7 t8 t9 t10} {
  catch $t
  puts "== $t"
  puts $::errorInfo
}
