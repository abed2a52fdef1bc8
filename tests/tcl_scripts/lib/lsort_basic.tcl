proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsort {banana apple Cherry}
t lsort -ascii {b a B A}
t lsort -nocase {b a B A}
t lsort -integer {10 2 33 -4 0x10}
t lsort -real {1.5 -2 1e2 .5}
t lsort -dictionary {a10 a2 A1 b01 b1 B1}
t lsort -decreasing {a c b}
t lsort -increasing {a c b}
t lsort -unique {c a b a c}
t lsort {}
t lsort {single}
t lsort -integer {1 x}
t lsort -real {1 y}
t lsort -bogus {a}
t lsort
