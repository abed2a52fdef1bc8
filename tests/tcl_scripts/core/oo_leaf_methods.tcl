# methods whose body runs no command (incr/set/return of parameters and
# declared variables): what the object's variables, traces, redefinitions
# and errors do between and during such calls
oo::class create Acc {
    variable n total
    constructor {} { set n 0 }
    method add {k} { incr n $k }
    method bump {} { incr n }
    method get {} { set n }
    method put {v} { set n $v }
    method both {a b} { set total $a; incr total $b; return $total }
    method ret {x} { return $x }
    method shadow {n} { incr n 100 }
    method viaMy {k} { my add $k; my add $k }
}
set a [Acc new]
set ns [info object namespace $a]
for {set i 0} {$i < 100} {incr i} { $a add $i }
puts [$a get]
puts [$a both 3 4]
puts [$a ret hello]
puts [$a shadow 1]
puts [$a get]
puts [$a viaMy 5]
# the variable unset and made again from outside between calls
unset ${ns}::n
puts [info exists ${ns}::n]
puts [catch {$a get} msg]:$msg
puts $::errorInfo
puts [info exists ${ns}::n]
puts [$a bump]
puts [set ${ns}::n]
namespace eval $ns { set n 40 }
puts [$a add 2]
# an array in its place
unset ${ns}::n
array set ${ns}::n {x 1}
puts [catch {$a add 1} msg]:$msg
puts [catch {$a put 1} msg]:$msg
unset ${ns}::n
puts [$a put 7]
# a link from outside sees the method's writes and the method sees its
upvar #0 ${ns}::n outside
puts [$a add 1]
puts $outside
set outside 100
puts [$a add 1]
# a trace on the variable runs on every call, also after a leaf call
set ::log {}
trace add variable ${ns}::n write [list apply {{args} { lappend ::log w }}]
$a add 1; $a add 1
puts $::log
trace remove variable ${ns}::n write [list apply {{args} { lappend ::log w }}]
$a add 1
puts $::log
# errors: wrong arguments, bad values, the trace of a failing leaf
puts [catch {$a add} msg]:$msg
puts [catch {$a add 1 2} msg]:$msg
puts [catch {$a add x} msg]:$msg
puts $::errorInfo
puts [catch {$a both 1 y} msg]:$msg
puts $::errorInfo
puts [$a get]
# incr redefined (and then restored): the object's methods see it
rename incr _incr
proc incr {v {k 1}} { upvar 1 $v x; set x [expr {$x + 1000 * $k}] }
puts [$a add 1]
puts [$a bump]
rename incr {}
rename _incr incr
puts [$a add 1]
# a method redefined, a variable declared anew, a mixin in between
oo::define Acc method add {k} { incr n [expr {2 * $k}] }
puts [$a add 1]
oo::define Acc variable -append extra
puts [$a add 1]
oo::class create Twice { method add {k} { next $k; next $k } }
oo::objdefine $a mixin Twice
puts [$a add 1]
oo::objdefine $a mixin
puts [$a add 1]
# many objects, each its own variable
set objs {}
for {set i 0} {$i < 5} {incr i} { lappend objs [Acc new] }
foreach o $objs { $o add 3 }
foreach o $objs { $o add [llength $objs] }
puts [lmap o $objs { $o get }]
foreach o $objs { $o destroy }
# an object method and a class method of the same name
oo::objdefine $a method get {} { my variable n; return object:$n }
puts [$a get]
oo::objdefine $a deletemethod get
puts [$a get]
$a destroy
puts [info exists ${ns}::n]
