proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict merge {a 1 b 2} {c 3 a 4}
t dict merge {} {a 1}
t dict merge {a 1} {}
t dict replace {a 1 b 2 c 3} b 20 a 10
t dict remove {a 1 b 2} a a
t dict keys [dict replace {z 1} a 2 m 3]
set d {x 1 y 2}
t dict set d x 9
t dict keys $d
t dict unset d x
t dict set d x 0
t dict keys $d
