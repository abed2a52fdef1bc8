proc loop {} {
    set n 0
    for {set i 0} {$i < 3} {incr i} { incr n }
    return $n
}
puts [loop]
rename incr _incr
proc incr {var {by 1}} { upvar $var v; set v [expr {$v + $by * 10}] }
puts [loop]
rename incr {}
rename _incr incr
puts [loop]
