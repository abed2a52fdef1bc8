proc e {args} { if {[catch {uplevel 1 $args} r o]} { puts "[list $args] -> $r | [dict get $o -errorcode]" } else { puts "[list $args] ok: $r" } }

e lindex {a b} x
e llength "a {b"
e lrange
e lset nosuch 0 a
set l {a b}
e lset l 5 x
e lsort -integer {a b}
e lsort -bogus {}
e lrepeat -1 a
e lsearch -index 5 {{a}} a
e split
