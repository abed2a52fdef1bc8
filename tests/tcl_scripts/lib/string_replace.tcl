proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string replace abcdef 1 2
t string replace abcdef 1 2 XY
t string replace abcdef 0 end Z
t string replace abcdef 4 2 XY
t string replace abcdef -2 0 XY
t string replace abcdef 5 99 XY
t string replace abcdef 6 7 XY
t string replace abcdef end end !
t string replace abc
