proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d {a {b {c {d deep}}}}
t dict get $d a b c d
t dict exists $d a b c d
t dict exists $d a b c e
t dict exists $d a b c d e
t dict get $d a b c
t dict get $d a x
t dict set d a b c d deeper
t dict get $d a b c d
t dict unset d a b c d
t dict get $d a b c
t dict set d a b q
t dict get $d a
