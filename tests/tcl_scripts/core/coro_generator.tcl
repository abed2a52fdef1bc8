# generator procs (rqs runs these as Python generators: rqs.tcl.coroutine_gen),
# compared with tclsh 8.6: values, loops, errors, deletion, redefinitions
proc count {} { set i 0; while 1 { yield [incr i] } }
coroutine c1 count
puts [list [c1] [c1] [c1] [info level] [info commands c1]]
rename c1 {}
puts "c1 left: [info commands c1]"
catch {c1} m; puts "$m | $::errorCode"

# resume values, the body's result, the command going at the end
proc acc {start} {
    set sum $start
    while {$sum < 10} {
        set x [yield $sum]
        incr sum $x
    }
    set sum
}
coroutine c2 acc 3
puts [list [c2 4] [c2 1]]
puts "end: [c2 5] | left: [info commands c2]"
catch {c2 a b} m; puts "$m | $::errorCode"

# for, if/elseif/else, break, continue, nested loops, append/lappend
proc kinds {n} {
    set out {}
    for {set i 0} {$i < $n} {incr i} {
        if {$i % 3 == 0} {
            yield "fizz $i"
        } elseif {$i % 3 == 1} then {
            continue
        } else {
            lappend out $i
            if {$i > 6} break
        }
        append out .
    }
    set j 0
    while {1} {
        incr j
        for {set k 0} {$k < 3} {incr k} { if {$k == $j} break; yield "$j.$k" }
        if {$j >= 2} { break }
    }
    yield $out
    expr {$j * 10}
}
coroutine c3 kinds 10
set got {}
while {[info commands c3] ne ""} { lappend got [c3] }
puts $got
coroutine c4 kinds 0
puts [list [c4] [c4] [c4] [c4] [info commands c4]]

# plain yield, empty bodies, yield at the end
proc tiny {} { yield; while 0 {}; if {0} {} else {}; yield }
coroutine c5 tiny
puts [list [c5 first] [c5 second] [info commands c5]]

# wrong arguments: reported as by the normal call
catch {coroutine c6 acc} m o; puts "$m | [dict get $o -errorinfo]"
catch {coroutine c6 acc 1 2} m; puts $m

# errors in the body: first run and later, conditions, the error trace
proc bad {x} { set n 0; while {$n < 2} { yield [incr n] }; incr x; yield $x }
coroutine c7 bad 1
puts [list [c7] [c7] [c7]]
coroutine c8 bad oops
puts [c8]
catch {c8} m o; puts $m; puts [dict get $o -errorinfo]; puts [dict get $o -errorcode]
puts "c8 left: [info commands c8]"
proc badcond {} {
    set d 0
    yield start
    while {1 / $d} { yield never }
}
coroutine c9 badcond
proc resume9 {} { c9 }
catch {resume9} m o; puts $m; puts [dict get $o -errorinfo]
proc badsub {} {
    yield one
    set y [expr {$nosuch + 1}]
}
coroutine c10 badsub
catch {c10} m o; puts $m; puts [dict get $o -errorinfo]
proc badyieldsub {} { set v abc; yield [incr v] }
catch {coroutine c11 badyieldsub} m o; puts $m; puts [dict get $o -errorinfo]
proc topbreak {} { yield 1; if {1} break }
coroutine c12 topbreak
catch {c12} m o; puts "$m | [dict get $o -errorinfo]"

# a coroutine resumed by another, and one inside a namespace
proc outer {} { coroutine inner count; while 1 { yield [list [inner] [inner]] } }
coroutine c13 outer
puts [list [c13] [c13]]
namespace eval ns {
    variable v 7
    proc gen {} { set k 0; while 1 { yield [list [namespace current] [incr k]] } }
    coroutine c14 gen
    proc gen2 {} { set k 0; while 1 { yield [incr k] } }
    coroutine c14b gen2
}
puts [list [ns::c14b] [info commands ns::c14*]]
puts [list [ns::c14] [ns::c14] [info commands ns::c14]]

# `yield` redefined while one is suspended, and back again
coroutine c16 count
puts [c16]
rename yield _yield
proc yield {v} { puts "my yield $v"; _yield [expr {$v * 2}] }
puts [list [c16] [c16]]
rename yield {}
rename _yield yield
puts [list [c16] [c16]]
rename c16 {}

# an execution trace on yield, added while suspended
coroutine c17 count
puts [c17]
proc tr {args} { puts "trace: [lrange $args 0 end-1]" }
trace add execution yield enter tr
puts [list [c17] [c17]]
trace remove execution yield enter tr
puts [c17]
rename c17 {}

# `incr` redefined while one is suspended: later rounds call the new one
coroutine c15 count
puts [c15]
rename incr _incr
proc incr {name} { upvar 1 $name v; set v [expr {$v + 100}] }
puts [list [c15] [c15]]
rename incr {}
rename _incr incr
puts [list [c15] [info commands c15]]
rename c15 {}

# deleted from inside a resume of another coroutine, and by namespace deletion
coroutine c18 count
coroutine c19 apply {{} { yield; rename c18 {}; yield [info commands c18] }}
puts "c19: [c19]"
namespace eval ns2 { proc gen {} { while 1 { yield x } }; coroutine c20 gen }
namespace delete ns2
puts "ns2: [info commands ns2::*] [namespace exists ns2]"

# list and format built-ins in the body; `list` redefined while suspended,
# and a namespace's own `list`
proc pairs {n} {
    for {set i 0} {$i < $n} {incr i} {
        set got [yield [list $i [expr {$i * $i}]]]
        lappend all [format %03d $got]
    }
    join $all ,
}
coroutine p1 pairs 4
puts [list [p1 5] [p1 7] [p1 8] [p1 9] [info commands p1]]
coroutine p2 pairs 3
puts [p2 1]
rename list _list
proc list {args} { puts "my list $args"; _list {*}$args }
puts [p2 2]
rename list {}
rename _list list
puts [list [p2 3] [info commands p2]]
proc lidx {l} { while 1 { set l [lrange $l 1 end]; yield [lindex $l 0] } }
coroutine p4 lidx {a b c d}
puts [list [p4] [p4] [p4] [llength [info commands p4]]]
proc badidx {} { yield [lindex {a b} x] }
catch {coroutine p5 badidx} m o; puts $m; puts [dict get $o -errorinfo]
namespace eval ns3 { proc list {args} { return "ns list" }; proc g {} { yield [list a] }; coroutine c g }
puts [list [ns3::c] [info commands ns3::c]]

# lambdas: apply {params body ?namespace?}
coroutine l1 apply {{} { set i 0; while 1 { yield [incr i] } }}
puts [list [l1] [l1] [info commands l1]]
coroutine l2 apply {{a b} { while {$a < $b} { set x [yield $a]; incr a $x }; list done $a }} 1 10
puts [list [l2 3] [l2 4] [l2 5] [info commands l2]]
namespace eval lns { proc helper {} {} }
coroutine l3 apply {{} { yield [list ns]; yield [expr {1 / 0}] } lns}
catch {l3} m o; puts $m; puts [dict get $o -errorinfo]
catch {coroutine l4 apply {{x} { incr x; yield $x }}} m o; puts $m; puts [dict get $o -errorinfo]
catch {coroutine l5 apply {{x} { incr x; yield $x }} oops} m o; puts $m; puts [dict get $o -errorinfo]
catch {coroutine l7 apply {{} { yield 1 } nosuchns}} m o; puts $m
coroutine l9 apply {{x y} { yield [list $x $y] }} p q
puts [list [l9] [lsort [info commands l?]]]
