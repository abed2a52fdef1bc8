# set (and lappend, append) return the variable's value after its write traces, as Tcl's
proc tr {args} { set ::x changed }
trace add variable x write tr
puts [set x v]
puts [set ::x w]
proc p {} { global x; puts [set x q]; set y [set x r]; puts $y; puts [set x [expr {1+2}]] }
p
set a(1) 0
proc tra {n1 n2 op} { upvar $n1 v; set v($n2) [expr {$v($n2)*2}] }
trace add variable a write tra
puts [set a(1) 5]
puts [eval set a(2) 6]
proc p2 {} { upvar a b; puts [set b(3) 7]; set i 4; puts [set b($i) 8] }
p2
puts [lappend z 1]
trace add variable z write {apply {args {set ::z [list mod]}}}
puts [lappend z 2]
puts [append z 3]
set u 1
trace add variable u write {apply {args {unset ::u}}}
puts [list [catch {set u 2} m] $m]
