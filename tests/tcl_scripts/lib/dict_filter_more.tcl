proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d {a1 1 a2 2 b1 3 b2 4}
t dict filter $d key *1
t dict filter $d key {a[12]}
t dict filter $d value {[24]}
t dict filter $d value 9
t dict filter $d key
t dict filter $d value
t dict filter $d script {k v} { expr {[string index $k 0] eq "b" && $v > 3} }
t dict filter $d k a*
t dict filter $d v 1
t dict filter $d s {k v} { expr {$v == 1} }
