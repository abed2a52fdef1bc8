foreach v {1.5 .5 5. 1e3 1E-3 -2.5e+2 inf -inf Infinity} {
    puts "$v -> [expr {$v + 0}]"
}
