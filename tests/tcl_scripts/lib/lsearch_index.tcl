proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set recs {{a 1 x} {b 2 y} {c 1 z}}
t lsearch -index 1 $recs 1
t lsearch -index 1 -all $recs 1
t lsearch -index 1 -all -inline $recs 1
t lsearch -index 2 -inline $recs y
t lsearch -index 1 -subindices $recs 2
t lsearch -index 1 -subindices -all $recs 1
t lsearch -index 1 -subindices -all -inline $recs 1
t lsearch -index 3 $recs a
t lsearch -subindices $recs a
t lsearch -index bad $recs a
t lsearch -index end -inline $recs z
t lsearch -index 0 -sorted $recs b
t lsearch -index 1 -integer -all $recs 1
