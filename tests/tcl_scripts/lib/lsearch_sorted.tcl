proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsearch -sorted {a b c d e} c
t lsearch -sorted {a b c d e} z
t lsearch -sorted -integer {1 3 5 7 9} 7
t lsearch -sorted -integer {1 3 5 7 9} 4
t lsearch -sorted -decreasing -integer {9 7 5 3 1} 3
t lsearch -sorted -real {1.0 2.5 3.75} 2.5
t lsearch -sorted -dictionary {a1 a2 a10} a10
t lsearch -bisect -integer {1 3 5 7} 6
t lsearch -bisect -integer {1 3 5 7} 0
t lsearch -bisect -integer {1 3 5 7} 9
t lsearch -bisect {a c e} c
t lsearch -bisect -decreasing -integer {7 5 3 1} 4
t lsearch -bisect -all {a b} a
t lsearch -sorted -all {a b b c} b
t lsearch -integer {1 2 3} 2
t lsearch -integer -all {1 2 3 2} 2
t lsearch -real {1.0 2.0} 2.0
