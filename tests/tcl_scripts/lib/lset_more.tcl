proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set x {}
t lset x 0 a
t lset x 1 b
t lset x end c
set y {a b c}
t lset y end-1 B
t lset y 0+1 Q
t lset y -1 z
set z {{a b} {c d}}
t lset z 1 end D
t lset z 0 2 E
t lset z 0 3 F
t lset z {} {}
t set z
set w 5
t lset w 0 6
t set w
