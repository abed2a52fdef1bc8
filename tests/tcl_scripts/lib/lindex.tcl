proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set l {a {b {c d}} e}
t lindex $l
t lindex $l 0
t lindex $l 1 1 0
t lindex $l {1 1 1}
t lindex $l end
t lindex $l end-2
t lindex $l 5
t lindex $l -1
t lindex $l end+1
t lindex $l 0+1
t lindex $l bogus
t lindex $l 1.5
t lindex $l {}
t lindex
