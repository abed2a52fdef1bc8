proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string
t string bogus
t string len abc
t string to abc
t string index abc
t string index abc x
t string range abc 0
t string first
t string last a
t string wordstart abc
t string reverse
t string bytelength
t string cat a
