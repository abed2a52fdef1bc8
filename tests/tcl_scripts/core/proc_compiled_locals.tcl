# Locals a proc body creates with set/incr/append/lappend (compiled inline),
# and what sees them: info locals/vars/exists, upvar/uplevel from callees,
# traces, array vs scalar errors, unset, global and namespace links.
proc mk {a b} { set c [expr {$a + $b}]; set d x; list [lsort [info locals]] $c $d }
puts [mk 1 2]
proc peek {} { uplevel 1 {set seen [info locals]}; upvar 1 c cc; set cc }
proc viaup {} { set c 5; peek }
puts [viaup]
proc makeit {} { upvar 1 z zz; set zz made }
proc callee_creates {} { makeit; set z }
puts [callee_creates]
proc arr_then_scalar {} { set a(1) x; set a 2 }
puts [list [catch arr_then_scalar m] $m $::errorCode]
proc scalar_then_elem {} { set a 1; set a(1) 2 }
puts [list [catch scalar_then_elem m] $m $::errorCode]
proc unset_then_set {} { set c 1; unset c; set r [info exists c]; set c 2; list $r $c [lsort [info locals]] }
puts [unset_then_set]
proc undef_read {} { set x 1; return $y }
puts [list [catch undef_read m] $m]
set g 10
proc glob {} { global g; set g 11; set h 1; list $g [lsort [info locals]] }
puts [list [glob] $g]
namespace eval ns { variable v 1 }
proc ns::p {} { variable v; set v 2; set w 3; list $v [lsort [info locals]] }
puts [list [ns::p] $ns::v]
proc traced {} {
    set log {}
    trace add variable t write [list apply {{args} {uplevel 1 {lappend log w}}}]
    set t 1
    set t [expr {$t + 1}]
    list $t $log
}
puts [traced]
proc trace_from_callee {} { tr; set q 1; set q 2; set ::qlog }
proc tr {} { uplevel 1 {trace add variable q write {apply {{a b o} {lappend ::qlog $a}}}} }
set qlog {}
puts [trace_from_callee]
proc lots {} { for {set i 0} {$i < 3} {incr i} { set x$i $i; set y [expr {$i * 2}] }; lsort [info locals] }
puts [lots]
proc recurse {n} { set loc $n; if {$n > 0} { recurse [expr {$n - 1}] }; set loc }
puts [recurse 4]
# at the top level and in namespace eval, set makes namespace variables
set top 1
namespace eval ns2 { set nv [expr {1 + 1}] }
puts [list [info exists ::ns2::nv] [info exists ::nv]]
proc lam {} { apply {{x} { set y [expr {$x * 3}]; list $y [info locals] }} 4 }
puts [lam]
proc coro_body {} { set c [expr {2 + 3}]; yield $c; set d 7; list $c $d [lsort [info locals]] }
coroutine co coro_body
puts [co]
# unset and info exists of a proc's own locals, links, elements and traced ones
proc unsets {} {
    set a 1; unset a; set r [list [info exists a]]
    set b(1) x; unset b(1); lappend r [info exists b] [info exists b(1)] [array size b]
    global gu; set gu 1; unset gu; lappend r [info exists gu] [info exists ::gu]
    upvar 1 outer o; unset o; lappend r [info exists o]
    set t 1; trace add variable t unset {apply {{a b o} {lappend ::ulog $a $o}}}; unset t
    lappend r [info exists t] [catch {unset t} m] $m
    set e(x) 1; upvar 0 e(x) ex; unset ex; lappend r [array names e] [info exists ex]
    set r
}
set outer 1; set ulog {}
puts [unsets]; puts [list $ulog [info exists outer]]
# incr makes a proc local that does not exist (literal, variable and bad amounts)
proc incrs {k} {
    incr a; incr b 5; incr c 0x10; incr d $k; incr e -3
    set r [list $a $b $c $d $e [lsort [info locals]]]
    lappend r [catch {incr f $k.5} m] $m [info exists f]
    lappend r [catch {incr g x} m] $m [info exists g]
    upvar 1 undefined_up u; incr u; lappend r $u
    trace add variable t write {apply {{a b o} {lappend ::ilog $a}}}; incr t 2; lappend r $t
    incr h([expr {1 + 1}]); lappend r [array get h]
    set r
}
set ilog {}
puts [incrs 7]; puts [list $ilog $undefined_up]
proc incrloop {} { foreach x {1 2 3} { incr n $x; incr m }; list $n $m }
puts [incrloop]
# dict commands on a proc local that does not exist yet
proc dicts {} {
    dict set a k 1; dict lappend b k x y; dict incr c k 3; dict append e k s
    set r [list $a $b $c $e [lsort [info locals]]]
    dict set arr(x) k 2; lappend r [array get arr]
    dict set ::gd k 3; lappend r $::gd
    upvar 1 updict ud; dict set ud k 4; lappend r $ud
    lappend r [catch {dict set s} m] $m [info exists s]
    set r
}
puts [dicts]; puts $updict
# lappend onto a local set to {} (the compiled lappend makes the list), and
# the first write of a new local by foreach/lassign (write_var's new local)
proc lapempty {} {
    set p {}; lappend p a; lappend p b; set r [list $p]
    set q ""; lappend q [expr {1 + 2}]; lappend r $q
    set t {}; trace add variable t write {apply {{a b o} {lappend ::llog [set ::tv [uplevel 1 [list set $a]]]}}}
    lappend t x; lappend r $t
    global gl; set gl {}; lappend gl g1; lappend r $gl
    set s " "; lappend s z; lappend r $s
    set n {}; lappend n {a b}; lappend r [llength $n] $n
    foreach fv {1 2} { lappend fl $fv }; lappend r $fv $fl
    lassign {x y} la lb; lappend r $la $lb
    foreach {f1 f2} {p q r} {}; lappend r $f1 $f2
    lappend r [catch {foreach ::nons::v {1} {}} m] $m
    lappend r [lsort [info locals]]
}
set llog {}
puts [lapempty]; puts [list $llog $gl]
proc lapelem {} { upvar 1 uparr(e) ue; set ue {}; lappend ue u1; set ue }
puts [list [lapelem] [array get uparr]]
proc lapdeep {v d} {
    if {$d == 0} { return "<$v>" }
    set parts {}
    foreach e $v { lappend parts [lapdeep $e [expr {$d - 1}]] }
    return "\[[join $parts ,]\]"
}
puts [lapdeep {{a b} {c {d e}}} 2]
# incr of a local holding a string (`set n 0`) and by a command's result
proc val {x} { return $x }
proc incrstr {} {
    set r {}
    foreach v {0 07 " 3 " 0x10 -5 0b11 0o7 99999999999999999999} {
        set n $v; incr n; lappend r $n
        set n $v; incr n [val 2]; lappend r $n
    }
    foreach a {1 " 2" 0x3 -1 0o10 12345678901234567890} { set n 5; incr n [val $a]; lappend r $n }
    foreach {v a} {08 1 1.5 1 abc 1 1 08 1 1.5 1 abc 08 abc {} 1} {
        set n $v; lappend r [catch {incr n [val $a]} m] $m $::errorCode $n
        set n $v; lappend r [catch {incr n} m] $m
    }
    set t 4; trace add variable t write {apply {{a b o} {lappend ::tlog [uplevel 1 [list set $a]]}}}
    incr t [val 3]; incr t; lappend r $t
    global gi; set gi 10; incr gi [val 5]; incr gi; lappend r $gi
    upvar 1 iarr(k) ie; set ie 7; incr ie [val 1]; incr ie; lappend r $ie
    set r
}
set tlog {}
puts [incrstr]; puts [list $tlog $gi [array get iarr]]
# a one-command loop body changing its list or dict in place (the loop no
# longer holds the last result), and values shared with other variables
proc inplace {} {
    set l {}; foreach x {1 2 3} { lappend l $x }
    set keep $l; foreach x {4 5} { lappend l $x }
    set d {}; foreach x {a b a} { dict incr d $x }
    set dk $d; foreach x {a c} { dict incr d $x }
    for {set i 0} {$i < 3} {incr i} { lappend f $i }
    set n 0; while {$n < 2} { lappend w $n; incr n }
    set y [lmap x {1 2} { lappend z $x }]
    list $l $keep $d $dk $f $w $y $z
}
puts [inplace]
# the same at top level (foreach and lmap evaluated by their commands)
set tl {}; foreach x {1 2 3} { lappend tl $x }; set tkeep $tl; foreach x {4} { lappend tl $x }
set td {}; foreach x {a b a} { dict incr td $x }
set ty [lmap x {1 2} { lappend tz $x }]
puts [list $tl $tkeep $td $ty $tz]
# dict for with a one-command body changing a list in place
proc dforl {d} { set p {}; dict for {k v} $d { lappend p $k }; set keep $p; dict for {k v} {z 1} { lappend p $k }; list $p $keep }
puts [dforl {a 1 b 2 c 3}]
set dp {}; dict for {k v} {x 1 y 2} { lappend dp $k$v }; puts $dp
# a for step that changes a list in place
proc forstep {} { set p {}; for {set i 0} {$i < 3} {lappend p [incr i]} {}; set keep $p; for {} {$i < 5} {lappend p [incr i]} {}; list $p $keep }
puts [forstep]
