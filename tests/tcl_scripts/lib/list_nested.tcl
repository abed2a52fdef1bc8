proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set m {{1 2 3} {4 5 6} {7 8 9}}
t lindex $m 1 2
t lindex $m end end
t lindex $m {0 0}
t lrange [lindex $m 2] 1 end
t lsearch -index 1 $m 5
t lset m 1 1 X
t lmap row $m {lindex $row 0}
t llength [concat {*}$m]
t lsort -integer -decreasing [concat {*}$m]
t lreverse [lindex $m 0]
