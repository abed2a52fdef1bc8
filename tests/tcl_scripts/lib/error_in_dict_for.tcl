set d {a 1 b 2}
dict for {k v} $d {
    if {$v > 1} { error "too big: $k" }
    puts "$k ok"
}
