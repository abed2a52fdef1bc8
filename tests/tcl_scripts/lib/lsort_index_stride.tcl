proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set data {{apple 3} {pear 1} {fig 2} {kiwi 1}}
t lsort -index 1 $data
t lsort -index 1 -integer -decreasing $data
t lsort -index 0 $data
t lsort -index end $data
t lsort -index 2 $data
t lsort -stride 2 {b 1 a 2 c 0}
t lsort -stride 2 -index 1 {b 1 a 2 c 0}
t lsort -stride 2 -index 1 -integer -decreasing {b 1 a 2 c 0}
t lsort -stride 3 {a b}
t lsort -stride 1 {a b}
t lsort -indices {c a b}
t lsort -indices -decreasing {c a b}
t lsort -unique -index 0 {{a 1} {b 2} {a 3}}
t lsort -index {1 0} {{x {b 1}} {y {a 2}}}
