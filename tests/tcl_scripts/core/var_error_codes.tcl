# errorCode of reading/unsetting undefined variables: TCL READ/UNSET VARNAME where the variable
# exists undefined (upvar, global, variable), TCL LOOKUP VARNAME ?name? where none is found;
# upvar of array elements, array set on them (issue 18)
proc show {s} { set o {}; set r [catch {uplevel #0 $s} m o]; puts "$s -> $r $m | [expr {[dict exists $o -errorcode] ? [dict get $o -errorcode] : {-}}]" }
array set a {x 1 y 2}
show {proc p {} { upvar a(x) v; set v }; p}
show {proc p {} { upvar a(z) v; set v }; p}
show {proc p {} { upvar a(z) v; set v 5 }; p; set a(z)}
show {proc p {} { upvar a v; set v(x) }; p}
show {proc p {} { upvar a v; set v(q) }; p}
show {proc p {} { upvar a(x) v; array set v {} }; p}
show {proc p {} { upvar a(x) v; set v(1) 2 }; p}
show {proc p {} { upvar a(x) v(1) }; p}
show {proc p {} { upvar 0 a(x) b; set b }; p}
show {upvar 0 a(x) b; set b}
show {upvar 0 a(x) b; set b 9; set a(x)}
show {upvar 0 a b; set b(y)}
show {upvar 0 a(nope) c; set c}
show {upvar 0 a(nope) c; unset c}
show {upvar 0 a(nope) c; info exists c}
show {proc q {} { uplevel 1 {set nosuch} }; q}
show {proc q {} { uplevel 1 {set a(nosuch)} }; q}
show {proc q {} { uplevel 1 {set a} }; q}
show {proc q {} { uplevel #0 {set ::a(nosuch)} }; q}
show {proc q {} { uplevel {incr nosuch2 x} }; q}
show {proc q {} { upvar 1 nosuch z; set z }; q}
show {proc q {} { upvar 1 nosuch z; lappend z(1) 3 }; q}
show {proc q {} { upvar 1 a z; unset z(x); array names z }; q}
show {proc q {} { upvar #1 a z }; q}
show {proc q {} { upvar 2 a z }; q}
show {upvar 1 a z}
show {proc q {} { global a(x) }; q}
show {proc q {} { variable a(x) }; q}
show {namespace eval n { variable a(x) }}
show {proc q {} { upvar a(y) y; set y }; q}
show {proc q {} { upvar 1 a(y) a(z) }; q}
show {set e 1; proc q {} { upvar e e; set e(1) 2 }; q}
show {set nosuch(1)}
show {unset nosuch(1)}
show {proc p {} {upvar #0 q8 z; set z(1)}; p}
show {proc p {} {global q7; set q7(1)}; p}
show {proc p {} {set y x; set ${y}(1)}; p}
show {namespace eval nn2 {variable w}; set nn2::w(1)}
show {proc p {} {upvar #0 q6 z; unset z(1)}; p}
show {set s 1; set s(1)}
show {set s 1; unset s(1)}
show {proc p {} {set y x; set $y}; p}
show {proc p {} {set x(1) 1; set x(2)}; p}
show {set nosuch}
show {set g 1; unset g; set g}
show {set g(1) 1; unset g(1); set g(1)}
show {set g(1) 1; set g}
show {proc p {} {global zz; set zz}; p}
show {proc p {} {variable zz; set zz}; p}
show {namespace eval nn {variable v}; set nn::v}
show {proc p {} {upvar #0 q9 z; set z}; p}
show {proc p {} {upvar #0 q9 z; unset z}; p}
show {proc p {} {lappend x(1); unset x(2)}; p}
show {proc p {} {set x [list]; dict get $x}; p}
show {apply {{} {set y x; set $y}}}
set a(x) 1
foreach s {{set s2 1; array set s2 {}} {set s3 1; array set s3 {a 1}} {proc p {} { upvar a(x) v; array set v {} }; p} {proc p {} { upvar a(x) v; array set v {q 1} }; p} {array set a(x) {}} {upvar 0 a(x) w; array set w {1 2}}} {set o {}; catch $s m o; puts "$s: $m | [dict get $o -errorcode]"}
