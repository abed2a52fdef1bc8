proc grade {n} {
    if {$n >= 90} { return A } elseif {$n >= 80} { return B } elseif {$n >= 70} { return C } else { return F }
}
foreach n {95 85 75 10} { puts [grade $n] }
