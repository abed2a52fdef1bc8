proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d {apple 1 banana 2 avocado 3 cherry 4}
t dict filter $d key a*
t dict filter $d key a* c*
t dict filter $d key z*
t dict filter $d value 2
t dict filter $d value {[13]}
t dict filter $d script {k v} { expr {$v % 2 == 0} }
t dict filter $d script {k v} { if {$v == 3} break; expr 1 }
t dict filter $d script {k v} { if {$v == 1} continue; expr 1 }
t dict filter $d script {k v} { string match *an* $k }
t dict filter $d bogus
t dict filter $d
t dict filter $d script {k} {}
t dict filter $d script {k v} { expr {"x"} }
