proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lrange {a b c d e} 1 3
t lrange {a b c d e} 3 1
t lrange {a b c d e} -3 1
t lrange {a b c d e} end-1 end
t lrange {a b c d e} 2 99
t lrange {a {b c} d} 1 1
t lrange {a b}
t linsert {a b c} 0 x
t linsert {a b c} end x y
t linsert {a b c} end-1 x
t linsert {a b c} 99 x
t linsert {a b c} -5 x
t linsert {} 0 x
t linsert {a b c} x y
t linsert {a}
