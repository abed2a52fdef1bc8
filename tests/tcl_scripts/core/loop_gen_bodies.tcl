# for/while loops generated as Python source (rqs.tcl.loop_gen): bodies of
# several commands, if/elseif/else written inline, incr in place; signals,
# errors and their errorInfo, redefinitions, traces and limits as tclsh
proc show {script} {
    set code [catch {uplevel 1 $script} msg opts]
    puts [list $code $msg]
    if {$code == 1} { puts [dict get $opts -errorinfo] }
}
proc shapes {} {
    set a 0; set b 0; set c 0; set l {}
    for {set i 0} {$i < 20} {incr i} {
        if {$i % 3 == 0} { incr a } elseif {$i % 3 == 1} { incr b 2 } else { incr c -1 }
        if {$i == 5} continue
        if {$i > 15} { if {$i == 17} { break } else { lappend l x } }
        lappend l $i
    }
    set k 0
    while {$k < 10} { incr k; if {$k & 1} {} else { lappend l w$k } }
    for {set j 0} {$j < 3} {incr j} {}
    for {set j 10} {$j > 0} {incr j -4} { lappend l $j }
    return [list $a $b $c $i $j $k $l]
}
show shapes
proc errs {n} {
    for {set i 0} {$i < 5} {incr i} {
        set x $i
        if {$i == $n} { error "boom $i" } else { incr x }
    }
}
show {errs 2}
proc errcond {} {
    set v 0
    for {set i 0} {$i < 3} {incr i} {
        if {$v + 1 > 0} { set v abc }
    }
}
show errcond
proc erriincr {} {
    set s 0
    for {set i 0} {$i < 3} {incr i} { set t 1; incr s; if {$i == 1} { set s x } }
}
show erriincr
proc ret {} {
    for {set i 0} {$i < 10} {incr i} { set y 1; if {$i == 4} { return found$i } }
    return none
}
show ret
proc redefine {} {
    set n 0
    for {set i 0} {$i < 6} {incr i} {
        if {$i == 2} { proc incr {v args} { upvar 1 $v x; set x [expr {$x + 100}] } }
        if {$i % 2 == 0} { incr n } else { incr n }
    }
    rename incr {}
    return [list $n $i]
}
rename incr ::tcl_incr
proc ::incr {args} { uplevel 1 ::tcl_incr $args }
show redefine
rename ::tcl_incr ::incr
proc traced {} {
    set log {}
    set n 0
    trace add variable n write [list apply {{lv args} { upvar 1 $lv l; lappend l w }} log]
    for {set i 0} {$i < 3} {incr i} { if {$i >= 0} { incr n } else { incr n 2 } }
    return [list $n $log]
}
show traced
proc strvar {} {
    set n 0
    for {set i 0x0} {$i < 3} {incr i} { if {$i eq "0x0"} { set n str } else { append n . } }
    set w " 1"
    while {$w < 4} { set w "[expr {$w + 1}] "; append n + }
    return [list $n $i $w]
}
show strvar
show {for {set i 0} {$i < 3} {incr i} { set q $i; if {$i == 1} { break } }; set i}
show {set i 0; while {$i < 5} { incr i; if {$i == 2} { continue } elseif {$i == 4} { break } }; set i}
show {for {set i 0} {$i < 2} {incr i} { set z 1; nosuchcmd $i }}
interp create c
c limit commands -value 2000
show {c eval {for {set i 0} {$i < 100000000} {incr i} { if {$i < 0} { incr x } else { incr y } }}}
c limit commands -value {}
c limit time -seconds [expr {[clock seconds] + 1}] -granularity 1
show {c eval {set i 0; while 1 { if {$i < 0} { incr x } }}}
interp delete c
proc bounds {} {
    set n 4; set l {}
    for {set i 0} {$i < $n} {incr i} { lappend l $i; if {$i == 1} { set n 3 } }
    set n 2.5
    for {set i 0} {$i < $n} {incr i} { lappend l f$i }
    set n 0x3
    for {set i 0} {$i < $n} {incr i} { lappend l h$i }
    unset n
    catch {for {set i 0} {$i < $n} {incr i} {}} m
    return [list $l $m]
}
show bounds
proc each {l} {
    set s 0; set out {}
    foreach x $l {
        if {$x % 2} { incr s $x } elseif {$x == 4} { continue } else { lappend out $x }
        if {$x > 7} break
        lappend out .
    }
    foreach y {} { error never }
    foreach z {a b} {}
    array set arr {}
    catch {foreach arr {1 2} { set q 1 }} m1
    set bad "a \{b"
    catch {foreach w $bad { set q 1 }} m2
    catch {foreach w {1 2 x 3} { set q [expr {$w + 1}] }} m3
    return [list $s $out $x $z $m1 $m2 $m3 $::errorInfo]
}
show {each {1 2 3 4 5 6 8 9 10}}
proc eachret {} { foreach x {1 2 3} { set y $x; if {$x == 2} { return r$x } }; return none }
show eachret
