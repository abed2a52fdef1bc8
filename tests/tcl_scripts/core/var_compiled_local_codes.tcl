# reading or unsetting an undefined variable in a proc: TCL READ/UNSET VARNAME for a name
# the body refers to literally (Tcl's compiled local: its slot exists), TCL LOOKUP VARNAME
# name for one it does not (a dynamic name, a qualified one)
proc a {} { puts $zz }
proc c {} { set n zz; puts [set $n] }
proc d {} { catch {puts $zz} m o; return -options $o $m }
proc f {} { if 1 {puts $zz} }
proc g {} { puts [set zz] }
proc h {} { set zz }
proc i {{x 1}} { unset x; puts $x }
proc j {} { puts "a $zz b" }
proc k {} { puts ${zz} }
proc l {} { puts $zz(1) }
proc m {} { set zz(2) 1; puts $zz(1) }
proc n {} { incr zz }
proc o {} { append zz }
proc p {} { lappend zz }
proc q {} { puts $::zz }
proc r {} { puts $ns::zz }
proc s {} { foreach k {1} { puts $zz } }
proc t {} { while 1 { puts $zz } }
proc u {} { apply {{} {puts $zz}} }
proc w {} { lindex $zz 0 }
proc x {} { expr {$zz + 1} }
proc y {} { dict get $zz a }
proc z {} { string length $zz }
proc z2 {} { list [info exists zz] $zz }
proc z3 {} { global gg; puts $gg }
proc z4 {} { upvar #0 gg2 q; puts $q }
proc z5 {} { variable vv; puts $vv }
proc z6 {} { set l [list $zz] }
proc z7 {} { subst {$zz} }
proc z8 {} { lmap q {1} {set zz} }
proc z9 {args} { uplevel 1 $args }
foreach p {a c d f g h i j k l m n o p q r s t u w x y z z2 z3 z4 z5 z6 z7 z8} {
  set c [catch {$p} m o]; puts "$p: $c $m | [expr {$c ? [dict get $o -errorcode] : {}}]"
}
catch {z9 puts $zz} m o; puts "z9: $m | [dict get $o -errorcode]"
catch {z9 set zz} m o; puts "z9b: $m | [dict get $o -errorcode]"
proc y1 {} { set zz 1; unset zz; puts $zz }
proc y2 {} { upvar 0 zz w; puts $w }
proc y3 {} { array set zz {}; puts $zz }
proc y4 {} { foreach {a zz} {1} { puts $zz } }
proc y5 {} { lassign {} zz; set zz }
proc y6 {} { set r [catch {set zz} m o]; return [dict get $o -errorcode] }
proc y7 {} { try { set zz } on error {m o} { return [dict get $o -errorcode] } }
proc y8 {} { switch a { a { puts $zz } } }
proc y9 {} { dict for {k v} {a 1} { puts $zz } }
foreach p {y1 y2 y3 y4 y5 y6 y7 y8 y9} {
  set c [catch {$p} m o]; puts "$p: $c $m | [expr {$c ? [dict get $o -errorcode] : {}}]"
}
proc u1 {} { unset zz }
proc u2 {} { unset zz(1) }
proc u3 {} { set n zz; unset $n }
proc u4 {} { set zz 1; unset zz; unset zz }
foreach p {u1 u2 u3 u4} { set c [catch {$p} m o]; puts "$p: $c $m | [expr {$c ? [dict get $o -errorcode] : {}}]" }
proc tryit {script} {
    set code [catch {uplevel 1 $cript} msg opts]
    puts [list $code $msg [dict get $opts -errorcode]]
}
tryit {interp}
proc try2 {script} { set code [catch {uplevel 1 $cript} msg opts]; puts [dict get $opts -errorcode] }
try2 x
proc try3 {script} { catch {uplevel 1 $cript} msg opts; puts [dict get $opts -errorcode] }
try3 x
proc try4 {script} { set c [catch {puts $cript} msg opts]; puts [dict get $opts -errorcode] }
try4 x
proc try5 {} { set c [catch {puts $cript} msg opts]; puts [dict get $opts -errorcode] }
try5
proc try6 {} { set c [catch {set cript} msg opts]; puts [dict get $opts -errorcode] }
try6
