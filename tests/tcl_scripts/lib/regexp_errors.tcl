proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp {(} a
t regexp {)} a
t regexp {[a} a
t regexp {a**} a
t regexp {*a} a
t regexp {a{3,1}} a
t regexp {a{256}} a
t regexp {\q} a
t regexp "a\\" a
t regexp {\2(a)} a
t regexp {(a)\2} a
t regexp {[z-a]} a
t regexp {[[:nope:]]} a
t regexp {[\W]} a
t regexp -inline a b c
t regexp -bogus a b
t regexp a
t regexp
t regexp -about {(a)(b)}
t regexp -about {a|}
t regexp -start x a a
