# coroutine/yield: values in and out, levels and frames inside a coroutine
proc gen {a} {
    puts "start [info level] [info level 0] [info coroutine]"
    set x [yield $a]
    puts "got $x level [info level]"
    inner
    set y [yield 2]
    puts "got2 $y"
    return end
}
proc inner {} {
    puts "inner level [info level] [uplevel 1 {info level}] [info coroutine]"
    puts [uplevel #0 {set ::g}]
    catch {uplevel 2 {set a}} m
    puts "up2: $m"
    puts "up1: [uplevel 1 {set x}]"
}
set g G
puts [coroutine c1 gen 1]
proc caller {} { puts "caller [info level]"; return [c1 hello] }
puts [caller]
puts [c1 world]
puts "gone: [info commands c1]"
puts "outside: [info coroutine]|"
coroutine c2 apply {{} {
    while 1 { set v [yield [info level]]; if {$v eq "stop"} break }
    return done
}}
puts [c2]
puts [c2 stop]
namespace eval foo { puts [coroutine c apply {{} {yield [namespace current]; yield [info level]}}] }
puts [foo::c]
puts [info coroutine]|
# a counter: state kept in the coroutine's frame between calls
proc counter {} { set n 0; while 1 { incr n [yield $n] } }
coroutine count counter
foreach k {1 2 3 4} { puts -nonewline "[count $k] " }
puts ""
puts [coroutine c8 apply {{} {yield [yield a]}}]
puts [c8 B]
puts [c8 C]
puts [info commands c8]
# replacing a suspended coroutine's name deletes the old one
proc p {} { coroutine x apply {{} { yield "[info level] [uplevel 1 {info level}]" }} }
puts [p]
puts "again: [coroutine x apply {{} {yield new}}]"
puts [x]
# one coroutine resuming another
coroutine inner2 apply {{} { while 1 { yield "in:[yield]" } }}
coroutine outer apply {{} { while 1 { inner2; yield [inner2 [info coroutine]] } }}
puts [outer]
puts [outer]
# deep recursion inside a coroutine
proc deep {n} { if {$n == 0} { return [yield bottom] } ; return [deep [expr {$n - 1}]] }
puts [coroutine d deep 300]
puts [d up]
