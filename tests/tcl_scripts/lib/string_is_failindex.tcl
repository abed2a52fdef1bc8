proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string is alpha -failindex i abc1def
puts $i
t string is digit -failindex i 12a
puts $i
t string is integer -failindex i 12x4
puts $i
t string is double -failindex i 1.5e
t string is list -failindex i "a b {c"
puts $i
t string is boolean -failindex i maybe
puts $i
t string is alpha -failindex j abc
t info exists j
t string is upper -strict -failindex k ""
puts $k
