proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lreplace {a b c d} 1 2
t lreplace {a b c d} 1 2 x y z
t lreplace {a b c d} 0 0 x
t lreplace {a b c d} end end x
t lreplace {a b c d} 2 1 x
t lreplace {a b c d} -3 -1 x
t lreplace {a b c d} 10 12 x
t lreplace {} 0 0
t lreplace {a b c d} 1 end
t lreplace {a b} x 1
t lreplace {a b} 1
