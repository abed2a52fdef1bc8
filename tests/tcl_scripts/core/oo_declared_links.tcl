# A method's declared variables (class `variable`): linked for the call,
# an undefined one gone at its end, unset/re-set inside the call seen by
# the namespace, one name or several, recursion through my, errors.
# (Not listed with info vars: Tcl makes a declared variable in the object
# namespace on first use and keeps it undefined; rqs links each for a call.)
oo::class create C {
    variable v w
    method get {} { if {[info exists v]} { return $v } { return none } }
    method setv {x} { set v $x; return [llength $v] }
    method unsetv {} { unset v; return [info exists v] }
    method unset_reset {x} { set v 0; unset v; set v $x; return $v }
    method touch {} { info exists v }
    method both {x} { set v $x; set w [list $x $x]; return "$v/$w" }
    method countdown {n} { if {$n > 0} { lappend v $n; my countdown [expr {$n - 1}] }; return [llength $v] }
    method boom {x} { set v $x; error "boom $x" }
    method relink {} { upvar #0 ::gv v; set v linked }
    method ns {} { list [info exists [self namespace]::v] [info exists [self namespace]::w] }
}
set c [C new]
puts [list get [$c get] touch [$c touch] ns [$c ns]]
puts [list setv [$c setv {a b c}] get [$c get] ns [$c ns]]
puts [list unsetv [$c unsetv] get [$c get] ns [$c ns]]
puts [list unset_reset [$c unset_reset 7] get [$c get] ns [$c ns]]
puts [list both [$c both q] ns [$c ns]]
$c unsetv
puts [list countdown [$c countdown 5] get [$c get]]
puts [list boom [catch {$c boom 9} m] $m [$c get]]
puts [lindex [split $::errorInfo \n] end]
set ::gv 0
puts [list relink [$c relink] gv $::gv get [$c get] ns [$c ns]]
set t {}
trace add variable [info object namespace $c]::v {read write} {apply {{a b op} {lappend ::t $op}}}
$c setv 3
$c get
puts [list traced $t [$c get]]
oo::define C method setv {x} { set v [list new $x]; return [llength $v] }
puts [list redefined [$c setv 4] [$c get]]
$c destroy
puts [list gone [info commands $c]]
