# append returns the variable's value after its write traces ran (Tcl's
# TclPtrSetVarIdx), compiled or not, at top level and in a proc
proc tr {args} { set ::x 100 }
set x 1
trace add variable x write tr
puts [incr x]
puts [incr x 5]
puts [append x a]
puts [append x a b]
puts [set x 3]
puts [lappend x b]
proc p {} {
    set y 1
    trace add variable y write {apply {args {uplevel 1 {set y 50}}}}
    list [incr y] [incr y 2] [set y 7] [append y z] [append y z w] [lappend y q]
}
puts [p]
proc p2 {} {
    set y 1
    trace add variable y write {apply {args {uplevel 1 {unset y}}}}
    list [append y z] [info exists y]
}
puts [p2]
set s 1
trace add variable s write {apply {args {set ::s 42}}}
puts [append s 2 3]
for {set i 0} {$i < 3} {incr i} { lappend r [append s $i] }
puts $r
