proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lreverse {a b c}
t lreverse {}
t lreverse {a {b c}}
t lrepeat 3 a
t lrepeat 2 a {b c}
t lrepeat 0 a
t lrepeat -2 a
t lrepeat x a
t lrepeat
t lassign {1 2 3} a b
puts "$a $b"
t lassign {1} a b c
puts "<$a> <$b> <$c>"
t lassign {1 2 3 4}
t lassign
t concat a b {c d}
t concat {  a  } {} "  " { b }
t concat {a {b c}} {{d e}}
t concat
