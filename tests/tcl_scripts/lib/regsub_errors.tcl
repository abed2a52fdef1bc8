proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regsub
t regsub a b
t regsub a b c d e
t regsub -bogus a b c
t regsub {(} a b
t regsub -start a b c d
t regsub -all -expanded { a \  b } "xa by" Q
t regsub -all -line -- {^-} "-a\n-b" +
