proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t lsearch -bisect -integer -start 4 {-3 -2 -1 3 6 8} 0
t lsearch -bisect -integer -start 0 {} x5
t lsearch -bisect -integer -inline {} B
t lsearch -sorted -integer -decreasing {} a
t lsearch -bisect -nocase -decreasing -start 2 {e D D c c A} x5
t lsearch -bisect -dictionary -inline -start 2 {a1 B x10} a
t lsearch -bisect -integer -decreasing -start 4 {9 9 8 3 1 0 -1 -3} 9
t lsearch -bisect -integer -start 4 {-5 -2 1 3} 1
t lsearch -sorted -start 10 {a b c} b
t lsearch -sorted -all -inline -start 10 {a b c} b
t lsearch -regexp -start 1 {} ?
t lsearch -index 0 -sorted {{a 1 x} {b 2 y} {c 1 z}} b
t lsearch -index 0 -sorted -subindices {{a 1 x} {b 2 y} {c 1 z}} c
t lsearch -sorted -nocase {a B c D} d
t lsearch -sorted -dictionary {a1 a2 a10 b} a10
t lsearch -bisect -real {0.5 1.5 2.5} 1.5
