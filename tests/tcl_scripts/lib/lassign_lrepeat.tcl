proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lassign {a b c d} x y
puts "$x $y"
t lassign {a} p q r
puts "<$p><$q><$r>"
t lassign {} z
puts "<$z>"
t lassign {{a b} c} u
puts $u
t lrepeat 3 {a b}
t llength [lrepeat 100 x]
t lrepeat 1 {}
t lrepeat 2 a b c
