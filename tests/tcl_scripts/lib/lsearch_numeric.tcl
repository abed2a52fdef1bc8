proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsearch -integer {10 20 30} 20
t lsearch -integer {10 20 30} 25
t lsearch -integer -not -all {10 20 30} 20
t lsearch -real {1.5 2.5 3.5} 2.5
t lsearch -real -all -inline {1.5 2.5 2.50 3.5} 2.5
t lsearch -sorted -integer -all {1 2 2 2 3} 2
t lsearch -sorted -integer -inline {1 2 3 4} 3
t lsearch -sorted -real {0.5 1.5 2.5} 1.5
t lsearch -bisect -real {0.5 1.5 2.5} 2.0
t lsearch -bisect -integer -inline {10 20 30} 25
t lsearch -sorted -decreasing {c b a} b
t lsearch -sorted -nocase {a B c} C
t lsearch -sorted -integer {1 2 3} x
