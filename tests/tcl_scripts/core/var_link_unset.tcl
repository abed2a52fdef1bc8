# A variable a link refers to stays when unset, so setting it again sets what
# the links see (var-3.8); a namespace variable unset by its qualified name
# goes (var-7.9); an upvar link to an element dangles once its array is
# unset (var-1.17, 1.18)
proc p {} { global gx; set gx 1; uplevel #0 {unset gx}; uplevel #0 {set gx 2}; return $gx }
puts [p]
namespace eval n { variable v 1 }
proc q {} { variable ::n::v; unset ::n::v; set ::n::v 5; return $v }
puts [q]
upvar #0 ga gb
set ga 1; unset ga; set ga 3; puts $gb
puts [info exists ga]
puts [lsort [info globals g*]]
namespace eval m { variable y 1; variable z }
unset m::y
puts [lsort [info vars m::*]]
namespace eval m { puts [lsort [info vars {[yz]}]] }
catch {unset aaaaa}
catch {unset xxxxx}
set aaaaa 77777
upvar #0 aaaaa xxxxx
puts [list [set xxxxx] [set aaaaa]]
upvar #0 aaaaa xxxxx
catch {unset aaaaa}
catch {unset xxxxx}
puts [info exists xxxxx][info exists aaaaa]
set aaaaa 456654
set xxxxx hello
upvar #0 aaaaa xxxxx
puts [set xxxxx]
proc e {} {
    array set x {1 2 3 4}
    upvar 0 x(1) foo
    unset x
    lappend r [catch {set foo} msg] $msg [info exists foo]
    lappend r [catch {set foo 3} msg] $msg $::errorCode
    set x(1) 7
    lappend r [catch {set foo} msg] $msg [info exists foo]
    lappend r [catch {set foo 3} msg] $msg $x(1)
    lappend r [catch {unset foo} msg] $msg
    lappend r [catch {append foo 3} msg] $msg
    lappend r [catch {lappend foo 3} msg] $msg
    lappend r [catch {incr foo} msg] $msg
}
puts [e]
proc e2 {} {
    upvar 0 y(1) foo
    lappend r [catch {set foo 5} msg] $msg [array get y]
    array unset y *
    lappend r [catch {set foo 6} msg] $msg [array get y]
    array unset y
    lappend r [catch {set foo 7} msg] $msg [array exists y]
}
puts [e2]
array set g {a 1}
upvar 0 g(a) ga2
unset g
puts [list [catch {set ga2 3} msg] $msg]
namespace eval test_ns_var {
    variable result
    proc p {} {
        array set x {1 2 3 4}
        upvar 0 x(1) foo
        lappend result [catch {set foo} msg] $msg
        unset x
        lappend result [catch {set foo 3} msg] $msg
    }
    set result [p]
    namespace delete [namespace current]
    puts $result
}
