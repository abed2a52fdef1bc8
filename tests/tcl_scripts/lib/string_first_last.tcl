proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string first b abcabc
t string first b abcabc 2
t string first b abcabc end-2
t string first bc abcabc -5
t string first z abcabc
t string first "" abc
t string first b
t string last b abcabc
t string last b abcabc 3
t string last b abcabc 0
t string last bc abcabc end
t string last "" abc
t string last z abc
t string first a abc x
