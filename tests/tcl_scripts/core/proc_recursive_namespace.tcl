namespace eval m {
    proc fact {n} { if {$n < 2} { return 1 }; expr {$n * [fact [expr {$n - 1}]]} }
}
puts [m::fact 20]
