foreach v {a b c d e} {
    switch $v {
        a - b - c { puts "$v: abc" }
        d { puts "$v: d" }
        default { puts "$v: other" }
    }
}
