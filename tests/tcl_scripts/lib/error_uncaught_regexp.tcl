proc check {s} {
    if {[regexp {(a} $s]} { return yes }
    return no
}
puts start
check abc
