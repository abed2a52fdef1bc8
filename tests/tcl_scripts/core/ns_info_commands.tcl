namespace eval q { proc a1 {} {}; proc a2 {} {} }
puts [lsort [info commands q::a*]]
puts [lsort [info procs ::q::*]]
puts [namespace eval q { lsort [info procs] }]
puts [info commands set]
puts [info commands nosuch]
