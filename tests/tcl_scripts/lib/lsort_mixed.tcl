proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsort -integer {5 -3 0 0x1F 017 +2}
t lsort -real {1e3 -inf inf 0.001 -0.5}
t lsort -ascii -decreasing {Zoo apple Apple zoo}
t lsort -nocase -unique {Zoo apple Apple zoo}
t lsort -unique {1 1.0 01}
t lsort -integer -unique {1 01 0x1}
t lsort -real -unique {1 1.0 1e0}
t lsort {"b c" "a b" "a a"}
t lsort -index 0 -integer {{3 a} {1 b} {2 c} {1 d}}
t lsort -index 0 -integer -decreasing {{3 a} {1 b} {2 c} {1 d}}
