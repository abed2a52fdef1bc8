# A coroutine whose body calls procs that cannot yield runs as a generator
# (rqs.tcl.coroutine_gen); these are its edge cases against tclsh.

proc step {i} { return [incr i] }
proc gen {} { set i 0; while 1 { set i [step $i]; yield $i } }
coroutine g gen
puts "basic [g] [g] [g]"

# a callee calling a callee, with defaults, args and a recursive one
proc twice {x {k 2}} { return [expr {$x * $k}] }
proc fact {n} { if {$n < 2} { return 1 }; set m [fact [expr {$n-1}]]; return [expr {$n * $m}] }
proc inner {x} { return [twice [step $x] 3] }
proc gen2 {} {
    set i 0
    while {$i < 5} { set v [inner $i]; incr i; yield [list $v [fact $i] [twice $i]] }
    return done
}
coroutine g2 gen2
for {set k 0} {$k < 5} {incr k} { puts "g2 [g2]" }
puts "g2 gone [info commands g2]"

# an error inside the callee: the message, errorCode and errorInfo
proc bad {x} { set y [incr x]; return [expr {$y + "a"}] }
proc gen3 {} { set i 0; while 1 { set i [step $i]; if {$i == 3} { bad $i }; yield $i } }
coroutine g3 gen3
puts "g3 [g3]"
puts "g3 [catch {g3} msg] $msg $::errorCode"
puts "info: $::errorInfo"
puts "g3 gone [info commands g3]"

# the callee redefined while suspended, to one that yields
proc gen4 {} { set i 0; while {$i < 6} { set i [step $i]; yield [list i $i] } }
coroutine g4 gen4
puts "g4 [g4]"
proc step {i} { yield [list inside $i]; return [incr i 10] }
puts "g4 [g4] [g4] [g4]"
proc step {i} { return [incr i] }

# the callee renamed away, then a trace added on it while suspended
coroutine g5 gen4
puts "g5 [g5]"
rename step step_saved
puts "g5 [catch {g5} msg] $msg"
puts "info: $::errorInfo"
rename step_saved step
coroutine g6 gen4
puts "g6 [g6]"
proc tracer {args} { puts "trace [lindex $args end] in [info coroutine] level [info level]" }
trace add execution step enter tracer
puts "g6 [g6]"
trace remove execution step enter tracer
puts "g6 [g6]"

# a callee whose callee yields: not a generator, the same results
proc deep {x} { yield [list deep $x]; return $x }
proc mid {x} { return [deep $x] }
proc gen7 {} { set i 0; while {$i < 3} { set i [mid [step $i]]; yield $i } }
coroutine g7 gen7
puts "g7 [g7] [g7] [g7] [g7]"

# break and continue codes returned by a callee in the loop
proc brk {i} { if {$i > 3} { return -code break } ; return $i }
proc cnt {i} { if {$i % 2} { return -code continue }; return $i }
proc gen8 {} {
    set i 0
    while 1 { set i [step $i]; set v [cnt $i]; set w [brk $i]; yield [list $v $w] }
    yield after
    return end
}
coroutine g8 gen8
puts "g8 [g8] [g8]"
proc gen9 {} { set i 0; while 1 { set i [step $i]; return -code error "stop at $i" } }
puts "g9 [catch {coroutine g9 gen9} msg] $msg"

# the nesting limit, for a recursive callee
interp recursionlimit {} 40
proc down {n} { if {$n == 0} { return 0 }; return [expr {1 + [down [expr {$n - 1}]]}] }
proc gen10 {n} { set r [down $n]; yield $r; set r [down [expr {$n * 20}]]; yield $r }
coroutine g10 gen10 3
puts "g10 [catch {g10} msg] $msg"
puts "g10 gone [info commands g10]"

# how deep a callee may go: from the top level and from inside a proc
proc gen11 {n} { yield [down $n] }
proc from_proc {n} { return [coroutine c$n gen11 $n] }
for {set n 34} {$n < 40} {incr n} {
    puts "depth $n: [catch {coroutine c$n gen11 $n} msg] $msg; [catch {from_proc $n} msg] $msg"
    catch {rename c$n {}}
}

# a return in the body itself: plain, in a loop, with codes and levels
proc r1 {} { set i 0; while 1 { set i [step $i]; if {$i > 2} { return "r1 at $i" }; yield $i } }
coroutine cr1 r1
puts "r1 [cr1] [cr1] [info commands cr1]"
# (not here: `-code return` and `-level 2`, where a catch in a loop body gets
# code 2 from tclsh, 0 from rqs, and -errorcode, whose place in the options
# differs: both so before the generator took such bodies)
foreach opts {{-code break} {-code continue} {-code 5} {-code ok -level 0} {-code error}} {
    proc r2 {} "yield 1; return $opts v"
    coroutine cr2 r2
    set c [catch {cr2} m o]
    dict unset o -errorinfo
    puts "r2 $opts: $c $m $o [info commands cr2]"
}

# a break, continue or error code from a callee in a yield's word and in set's
proc code_at {i k c} { if {$i == $k} { return -code $c "at $i" }; return $i }
foreach c {break continue error 5} {
    proc r3 {c} { set i 0; while {$i < 5} { incr i; yield [code_at $i 2 $c] }; yield after; return end }
    proc r4 {c} { set i 0; while {$i < 5} { incr i; set v [code_at $i 3 $c]; yield $v }; yield after; return end }
    foreach g {r3 r4} {
        set out {}
        lappend out [catch {coroutine cr $g $c} m] $m
        while {[info commands cr] ne ""} { lappend out [catch {cr} m] $m }
        puts "$g $c: $out"
    }
}
