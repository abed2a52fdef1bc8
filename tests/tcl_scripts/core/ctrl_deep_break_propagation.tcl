proc p {} {
    foreach x {1 2 3} {
        foreach y {a b c} {
            if {$y eq "b"} break
            puts "$x$y"
        }
        if {$x == 2} { return "returned at $x" }
    }
}
puts [p]
