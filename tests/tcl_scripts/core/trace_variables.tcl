# trace add/remove/info variable: scalars, arrays, elements, upvar, unset
proc tr {args} {global log; lappend log $args}
set log {}
trace add variable x write tr
trace add variable x read tr
set x 1; set x
puts $log
puts [trace info variable x]
trace remove variable x read tr
puts [trace info variable x]
set log {}; set x 2; puts "$x $log"

# whole array, then one element
trace add variable a write tr
set log {}
set a(1) 2
array set a {2 3}
puts $log
trace add variable a(5) {read write} tr
set log {}
set a(5) five; set y $a(5); set a(6) six
puts $log
puts [trace info variable a(5)]

# through upvar and a qualified name
proc p {} {upvar a b; set b(3) 4; set ::x 9}
set log {}
p
puts $log

# unset traces: explicit, element, and a proc local at return
trace add variable w unset tr
set w 1; set log {}; unset w; puts $log; puts [list [trace info variable w]]
set log {}; unset a(1); puts $log
proc q {} {set l 1; trace add variable l unset tr}
set log {}; q; puts $log

# a read trace supplies the value; traces are off while they run
trace add variable lazy read {set lazy computed ;#}
puts [set lazy]
proc bump {n1 n2 op} {upvar $n1 v; incr v 100}
set counter 1
trace add variable counter write bump
set counter 5
puts $counter
incr counter
puts $counter

# array operations, order of several traces, old-style traces
trace add variable aa array tr
set log {}; array names aa; array set aa {1 2}; array size aa; puts $log
trace add variable m write {tr first}
trace add variable m write {tr second}
set log {}; set m 1; puts $log
trace variable y rw tr
puts [trace vinfo y]
puts [trace info variable y]
set log {}; set y 7; puts $log
trace vdelete y rw tr
puts [list [trace vinfo y]]
trace add variable ops {unset write read array} tr
puts [trace info variable ops]
