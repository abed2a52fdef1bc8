set total 0
dict for {k v} {a 1 b 2 c 3 d 4} {
    if {$v == 2} continue
    if {$v == 4} break
    incr total $v
}
puts $total
set out {}
foreach outer {1 2} {
    dict for {k v} {x 10 y 20} {
        lappend out $outer$k$v
        if {$k eq "x"} continue
    }
}
puts $out
proc find {d want} {
    dict for {k v} $d {
        if {$v eq $want} { return $k }
    }
    return ""
}
puts [find {a 1 b 2} 2]
puts [find {a 1 b 2} 3]
set r [dict map {k v} {a 1 b 2} { if {$k eq "a"} { continue }; list $v $v }]
puts $r
