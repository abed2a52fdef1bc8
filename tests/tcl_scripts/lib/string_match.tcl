proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string match a* abc
t string match *c abc
t string match a?c abc
t string match {[a-c]*} bcd
t string match {[c-a]*} bcd
t string match {[xyz]} y
t string match {\*} *
t string match {a\?} a?
t string match {a\?} ab
t string match -nocase A* abc
t string match * ""
t string match "" ""
t string match ?? a
t string match {[]} a
t string match {[ab} a
t string match {a[} a
t string match "a*b*c" aXXbYYc
t string match "**" x
t string match
t string match -bad a a
