proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t concat a
t concat a b c
t concat " a " " b "
t concat "a\n" "\tb"
t concat {} {} {}
t concat {a b} {} {c {d e}}
t concat "{a" "b}"
t llength [concat {a b} {c d}]
