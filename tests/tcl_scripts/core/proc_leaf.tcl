# Procs whose body is one expression of their arguments ("leaf" bodies,
# which rqs runs in a reused frame): results, errors and their traces,
# redefinition of expr/return, recursion through them, rename.
proc add {a b} { return [expr {$a + $b}] }
proc neg {x} { expr {-$x} }
proc two {} { expr {2} }
proc cat3 {a b c} { return [expr {"$a$b$c"}] }
proc four {a b c d} { expr {$a * $b + $c * $d} }
puts [add 1 2]
puts [add 1.5 2]
puts [neg 7]
puts [two]
puts [cat3 x y z]
puts [four 1 2 3 4]
set s 0
for {set i 0} {$i < 100} {incr i} { set s [add $s $i] }
puts $s
# errors: message, errorInfo, errorCode
foreach call {{add x 1} {add 1} {add 1 2 3} {neg {}} {four 1 2 3 x} {add 1 [list 2 3]}} {
    set rc [catch $call msg]
    puts "$call -> $rc $msg"
    puts "  info: $::errorInfo"
    puts "  code: $::errorCode"
}
proc outer {x} { add $x $x }
catch {outer q} msg
puts "outer: $msg / $::errorInfo"
# a leaf called inside its own argument's substitution
puts [add [add 1 2] [add [add 3 4] 5]]
# the arguments are the call's values, not shared between calls
proc mk {a} { expr {$a} }
set l {}
foreach v {1 2 3} { lappend l [mk $v] }
puts $l
# info on a leaf proc
puts [info args add]
puts [info body add]
# rename, into a namespace
namespace eval ns {}
rename add ns::add
puts [ns::add 10 20]
rename ns::add add
# redefining expr makes the body call a command
rename expr _expr
proc expr {e} { return "expr<[uplevel 1 [list _expr $e]]> level [info level] [uplevel 1 {info locals}]" }
puts [add 3 4]
puts [neg 3]
rename expr {}
rename _expr expr
puts [add 3 4]
# a leaf redefined as a non-leaf and back
proc add {a b} { set c [expr {$a + $b}]; return [list $c [info level]] }
puts [add 1 1]
proc add {a b} { return [expr {$a + $b}] }
puts [add 1 1]
# traces on the leaf command itself
proc tr {args} { puts "trace: [lrange $args 0 end-1]" }
trace add execution add enter tr
puts [add 5 6]
trace remove execution add enter tr
puts [add 5 6]
# deep recursion limit reached at a leaf call
proc deep {n} { if {$n == 0} { return [add 1 1] } ; deep [expr {$n - 1}] }
puts [deep 50]
interp recursionlimit {} 40
puts [catch {deep 60} m]
puts $m
interp recursionlimit {} 1000
