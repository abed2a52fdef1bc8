proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string map {a 1 b 2} abcab
t string map {abc X ab Y a Z} abcaba
t string map {ab X abc Y} abcab
t string map -nocase {A 1} aAbB
t string map {} abc
t string map {"" x} abc
t string map {a} abc
t string map {a {} b {}} abcab
t string map {1 one 2 two} "1 2 3"
t string map -nocase {AB x} aBAbab
t string map
t string map {a b} x y
