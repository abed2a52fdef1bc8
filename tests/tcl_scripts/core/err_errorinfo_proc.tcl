proc a {} { b }
proc b {} {
    set x 1
    c $x
}
proc c {x} { error "c failed $x" }
catch a m
puts $m
puts $::errorInfo
puts $::errorCode
