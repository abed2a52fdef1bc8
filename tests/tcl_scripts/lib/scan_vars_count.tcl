proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t scan "1 2 3" "%d %d %d" a b c
puts "$a $b $c"
t scan "1 2" "%d %d %d" x y z
puts "$x $y [info exists z]"
t scan "abc" "%s %d" s n
puts "$s [info exists n]"
t scan "" "%s" q
t info exists q
t scan "  " "%s" q
t scan "7" "%n%d%n" p1 v p2
puts "$p1 $v $p2"
t scan "a b" "%c %c" c1 c2
puts "$c1 $c2"
