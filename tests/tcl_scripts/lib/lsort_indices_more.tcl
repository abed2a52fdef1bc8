proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsort -indices {b a c a}
t lsort -indices -unique {b a c a}
t lsort -indices -integer {10 2 33}
t lsort -indices -index 1 {{x 3} {y 1} {z 2}}
t lsort -indices -stride 2 -index 1 {x 3 y 1 z 2}
t lsort -indices {}
t lsort -stride 2 -decreasing {a 1 b 2 c 3}
t lsort -stride 2 -unique {a 1 a 2 b 3 a 4}
t lsort -stride 2 -index 1 -unique -integer {a 1 b 1 c 2}
t lsort -stride 2 -index end {a 1 b 0}
