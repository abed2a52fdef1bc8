# Binding of proc and lambda arguments (defaults, args, arity errors) and the
# lambda frame protocol: errors traced as lambda terms, upvar, nesting
puts [apply {{a {b 2} args} {list $a $b $args}} 1]
puts [apply {{a {b 2} args} {list $a $b $args}} 1 3 4 5]
catch {apply {{a b} {}} 1} m; puts $m
catch {apply {{a {b 1} args} {}}} m; puts $m
catch {apply {{x} {error boom}} 1} m; puts $::errorInfo
puts [apply {{x} {return -code ok [expr {$x*2}]}} 4]
namespace eval foo {}
puts [apply {{} {namespace current}} ]
puts [apply {{} {namespace current} foo} ]
proc p {{a 1} {b 2}} {list $a $b}
puts [p] ; puts [p 5]; catch {p 1 2 3} m; puts $m
proc q {args} {set args}
puts [q]; puts [q 1 2]
puts [list [apply {{x} { set y 1; upvar 1 z z; set z $x }} 9] $z]
catch {apply {{} {apply {{} {error deep}}}}} m; puts $::errorInfo
# the same lambda text again: its namespace looked up at each call
namespace eval n1 { proc who {} { return n1 } }
set L {{} {who} n1}
puts [apply $L]
namespace delete n1
puts [list [catch {apply $L} m] $m]
namespace eval n1 { proc who {} { return again } }
puts [apply $L]
interp create c
c eval {namespace eval n1 {proc who {} {return child}}}
puts [c eval [list apply $L]]
interp delete c
foreach k {1 2} { puts [list [catch {apply {{a::b} {}}} m] $m] }
foreach k {1 2} { puts [list [catch {apply {{a} {} {} x}} m] $m] }
proc rec {n} { apply {{n} { if {$n > 0} { rec [expr {$n - 1}] } else { info level } }} $n }
puts [rec 3]
# a parameter name given twice: its first argument stands
proc d {a a} { set a }
puts [d 1 2]
proc d3 {a b a} { list $a $b }
puts [d3 1 2 3]
proc d5 {a b c a e} { list $a $e }
puts [d5 1 2 3 4 5]
proc dd {a {a 9}} { set a }
puts [dd 1]; puts [dd 1 2]
proc da {a args} { set a }
puts [da 1 2]
puts [apply {{x x} {set x}} 1 2]
proc m {a b c d e} { list $e $d $c $b $a [lsort [info locals]] }
puts [m 1 2 3 4 5]
puts [list [catch {m 1 2 3 4} e] $e]
