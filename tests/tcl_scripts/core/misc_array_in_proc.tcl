proc count {words} {
    foreach w $words { incr c($w) }
    set out {}
    foreach k [lsort [array names c]] { lappend out $k $c($k) }
    return $out
}
puts [count {a b a c b a}]
