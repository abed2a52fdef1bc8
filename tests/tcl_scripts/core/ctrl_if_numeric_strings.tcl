foreach v {0 1 2 -1 0.0 0x0 00 " 1 "} {
    if {$v} { puts "$v true" } else { puts "$v false" }
}
