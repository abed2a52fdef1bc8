proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set x {a b c}
t lset x 0 A
t lset x end C
t lset x 3 D
t lset x 9 E
t lset x {} whole
set y {a {b c} {d {e f}}}
t lset y 1 0 B
t lset y {2 1 1} F
t lset y 2 1 5 G
t lset y 0 0 0 q
t set y
t lset nosuch 0 a
t lset x
t lset x 1 2 3
