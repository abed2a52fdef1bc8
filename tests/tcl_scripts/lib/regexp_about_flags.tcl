proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -about {abc}
t regexp -about {(a)(b(c))}
t regexp -about {(?:a)b}
t regexp -about {a{2,3}}
t regexp -about {a+?}
t regexp -about {\w+}
t regexp -about {(a)\1}
t regexp -about {x(?=y)}
t regexp -about {a*}
t regexp -about {[[:digit:]]}
t regexp -about {a|b|}
