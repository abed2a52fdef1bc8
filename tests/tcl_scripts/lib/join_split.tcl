proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t join {a b c}
t join {a b c} ""
t join {a {b c} d} ::
t join {}
t join {a b} , x
t split "a b c"
t split "a  b" " "
t split a:b:c :
t split a:b,c :,
t split abc {}
t split {} {}
t split "  "
t split "a\tb\nc"
t split
t split a b c
