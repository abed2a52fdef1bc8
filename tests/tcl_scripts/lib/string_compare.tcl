proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string compare abc abd
t string compare abd abc
t string compare abc abc
t string compare -nocase ABC abc
t string compare -length 2 abc abd
t string compare -nocase -length 2 ABx abY
t string compare a
t string compare -bogus a b
t string compare -length x a b
t string equal abc abc
t string equal abc ABC
t string equal -nocase abc ABC
t string equal -length 2 abx aby
t string equal -length -1 abx aby
t string equal "" ""
t string equal a
