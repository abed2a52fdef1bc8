proc p {x} {
    # comment line
    set y [expr {$x * 2}] ;# trailing
    # another
    return $y
}
puts [p 21]
