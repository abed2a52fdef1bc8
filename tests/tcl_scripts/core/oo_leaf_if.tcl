# methods whose body is an `if` that runs no command (a leaf, rqs.tcl.oo_leaf):
# clauses, results, errors and their traces, the object's variables and
# traces, and `if` itself redefined, against tclsh
oo::class create C {
    variable n flag
    constructor {} { set n 0; set flag 1 }
    method add {k} { if {$k >= 0} { incr n $k } }
    method pick {k} {
        if {$k < 0} {
            set n -1
        } elseif {$k == 0} then {
            set n zero
        } else {
            incr n $k
        }
    }
    method guarded {k} { if {$flag} { incr n $k } else { set n off } }
    method nested {a b} { if {$a} { if {$b > 1} { set n big } else { set n small } }; set n }
    method both {k} { if {$k eq "x"} { set n ex }; incr flag; return $flag }
    method strict {k} {
        set flag 1
        if {$k + 1 > 0} {
            incr n $k
        }
    }
    method func {k} { if {abs($k) > 1} { incr n } }
    method elem {k} { if {$k > 1} { incr n } }
}
set c [C new]
set ns [info object namespace $c]
for {set i -2} {$i < 5} {incr i} { lappend r [$c add $i] }
puts "add: $r"
foreach k {4 -3 5 0} { lappend p [$c pick $k] }
puts "pick: $p"
set ${ns}::n 0
puts "guarded: [$c guarded 2] [set ${ns}::flag 0; $c guarded 2]"
set ${ns}::flag 1
puts "nested: [$c nested 1 2] [$c nested 1 0] [$c nested 0 5]"
puts "both: [$c both x] [$c both y] [set ${ns}::n]"
# errors: a condition of a non-number, an incr of a non-integer, a missing variable
set ${ns}::n 1
puts [catch {$c strict abc} m]:$m
puts $::errorInfo
puts [catch {$c pick 0; $c add 2} m]:$m
puts $::errorInfo
unset ${ns}::flag
puts [catch {$c guarded 1} m]:$m
puts $::errorInfo
puts "flag exists: [info exists ${ns}::flag]"
set ${ns}::flag 1
set ${ns}::n 0
# a trace on a variable the condition reads, then removed
proc rd {args} { puts "read [lindex $args 0] [lindex $args 2]" }
trace add variable ${ns}::flag read rd
puts "traced: [$c guarded 3]"
trace remove variable ${ns}::flag read rd
puts "untraced: [$c guarded 3]"
# a math function or array element in a condition (not a leaf): the same
proc tcl::mathfunc::abs {x} { puts "my abs $x"; expr {$x < 0 ? -$x : $x} }
puts "func: [$c func -3]"
rename tcl::mathfunc::abs {}
# if redefined, then restored
rename if _if
proc if {args} { puts "my if: [lindex $args 0]"; uplevel 1 [list _if {*}$args] }
puts "redefined: [$c add 1]"
rename if {}
rename _if if
puts "restored: [$c add 1] [$c add 2]"
# wrong number of arguments
puts [catch {$c add} m]:$m
puts [catch {$c add 1 2} m]:$m
