# A proc body of two commands `if {c} {return $v}; return [expr {...}]`
# and calls whose argument is [expr {...}] (compiled specially, issue 16):
# results, errors and their errorInfo, traces, info frame, redefinitions.
proc fib {n} {
    if {$n < 2} { return $n }
    return [expr {[fib [expr {$n - 1}]] + [fib [expr {$n - 2}]]}]
}
puts [fib 15]
proc g {n} {
    if {$n} { return $undefined }
    return [expr {$n + 1}]
}
puts [g 0]
puts [catch {g 1} m]; puts $m; puts $::errorInfo
proc h {n} {
    if {$n < [nosuch]} { return $n }
    return $n
}
puts [catch {h 1} m]; puts $m; puts $::errorInfo
proc k {x} {
    if {$x > 0} { return $x }
    return [expr {$x / 0}]
}
puts [k 3]
puts [catch {k 0} m]; puts $m; puts $::errorInfo
proc call {a} { return [fib [expr {$a * 2}]] }
puts [call 5]
puts [catch {call abc} m]; puts $m; puts $::errorInfo
proc callerr {a} { set r [fib [expr {$a + [nosuch2]}]]; return $r }
puts [catch {callerr 1} m]; puts $m; puts $::errorInfo
# a read trace on the variable returned
proc tr {n} {
    trace add variable n read {apply {{a b op} {puts "read $a"}}}
    if {$n > 0} { return $n }
    return 0
}
puts [tr 7]
# an upvar-linked variable returned
set gv 42
proc up {n} {
    upvar #0 gv v
    if {$n} { return $v }
    return [expr {$v + 1}]
}
puts [up 1]
puts [up 0]
# info frame within the guard and within an [expr] argument
proc fr {n} {
    if {[dict get [info frame 0] cmd] ne "" && $n} { return [dict get [info frame 0] cmd] }
    return [expr {$n + 1}]
}
puts [fr 1]
proc lvl {n} { return $n }
proc fr2 {n} {
    if {$n > 5} { return [info level] }
    return [expr {[lvl [expr {[info level] + $n}]] + 0}]
}
puts [fr2 1]
puts [fr2 9]
# an execution trace on return, then return and expr redefined
proc tx {n} {
    if {$n} { return $n }
    return [expr {$n - 1}]
}
puts [tx 1]
trace add execution return enter {apply {{c op} {puts "enter: $c"}}}
puts [tx 1]
puts [tx 0]
trace remove execution return enter {apply {{c op} {puts "enter: $c"}}}
puts [tx 2]
rename expr _expr
proc expr {args} { return "expr($args)" }
proc ce {n} { return [lvl [expr {$n + 1}]] }
puts [ce 1]
rename expr {}
rename _expr expr
puts [ce 1]
rename return _return
proc return {args} { _return -level 2 "return($args)" }
puts [tx 1]
puts [tx 0]
rename return {}
rename _return return
puts [tx 3]
# a catch around the guard's return and a return with -code in the tail
proc rc {n} {
    if {$n} { return $n }
    return -code error "bad $n"
}
puts [catch {rc 0} m]; puts $m
puts [rc 4]
# the options of such a call, in apply, a coroutine and a method
proc p {n} { if {$n} { return $n }; return 0 }
puts [catch {p 1} r o]; puts "$r $o"
puts [catch {apply {{n} { if {$n} { return $n }; return 0 }} 5} r o]; puts "$r $o"
coroutine co apply {{n} { if {$n} { return $n }; return 0 }} 3
puts [info commands co]
oo::class create C { method m {n} { if {$n} { return $n }; return [expr {$n+1}] } }
puts [[C new] m 2]
puts [[C new] m 0]
