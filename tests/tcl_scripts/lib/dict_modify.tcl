proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict set d a 1
t dict set d b 2
t dict set d a 3
t dict set d c x 1
t dict set d c y 2
t dict set d a z 1
t dict unset d b
t dict unset d c x
t dict unset d nothere
t dict unset d q r
t set d
t dict replace {a 1 b 2} a 9 c 3
t dict replace {a 1}
t dict replace {a 1} b
t dict remove {a 1 b 2 c 3} b
t dict remove {a 1 b 2 c 3} b x a
t dict remove {}
t dict merge {a 1} {b 2} {a 3 c 4}
t dict merge {a 1}
t dict merge
t dict merge {a 1} {b}
t dict set
