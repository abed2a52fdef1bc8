proc a {} { b 1 }
proc b {n} {
    foreach i {1 2} {
        c $i
    }
}
proc c {i} { if {$i == 2} { set q [undefined_cmd $i] } }
a
