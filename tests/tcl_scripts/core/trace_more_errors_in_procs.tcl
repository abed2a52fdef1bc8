proc a1 {} { set x [lindex [list 1 2] [expr {1 + "a"}]] }
proc a2 {} { set d {a 1}; dict get $d zz }
proc a3 {} { foreach x {1 2} { set y [string index abc $x]; error "in loop $y" } }
proc a4 {} { a4b }
proc a4b {} { return -code error -errorcode {X} "from a4b" }
proc a5 {} { list [a5b] }
proc a5b {} { error "deep" }
proc a6 {x} { switch $x { a { expr {$x + 1} } } }
proc a7 {} { try { error "in try" } on error {m o} { error "rethrow $m" } }
proc a8 {} { lmap x {1 2} { if {$x == 2} { error "lmap $x" } } }
proc a9 {} { set l {1 2}; lset l 5 x }
proc a10 {} { uplevel 1 { error "uplevel err" } }
proc a11 {} { eval [list error "eval list err"] }
proc a12 {} { apply {{} { error "lambda err" }} }
proc a13 {} { incr undefined_var_name x }
proc a14 {} { while 1 { if {[incr n] > 2} { error "while $n" } } }
foreach t {a1 a2 a3 a4 a5 {a6 a} a7 a8 a9 a10 a11 a12 a13 a14} {
  catch $t
  puts "== $t"
  puts $::errorInfo
}
set x [a5b]
