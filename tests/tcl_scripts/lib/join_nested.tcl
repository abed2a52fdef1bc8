proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t join {{a b} {c d}} ,
t join {a {b {c d}}} " "
t join [list a "b c" d] |
t join {1 2 3} ""
t join "a\nb c" -
