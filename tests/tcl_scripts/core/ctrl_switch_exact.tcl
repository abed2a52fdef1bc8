proc t {x} {
    switch $x {
        a { return A }
        b - c { return BC }
        default { return D }
    }
}
puts [t a][t b][t c][t z]
puts [switch -exact -- -x {-x {set r dash} default {set r no}}]
puts [switch foo a {set r 1} foo {set r 2}]
puts [switch nomatch a {set r 1}]
