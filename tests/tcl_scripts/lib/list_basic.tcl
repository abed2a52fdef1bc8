proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t list a b {c d} "e f" {} \{ \} \$x
t list
t list {#a} b
t list "a\nb" "\t"
t llength {a b {c d}}
t llength {}
t llength "a {b"
t llength
t llength a b
