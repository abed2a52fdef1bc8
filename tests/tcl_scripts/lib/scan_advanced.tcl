# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t scan "hello world" {%[a-z] %[a-z]}
t scan "abc123" {%[^0-9]%d}
t scan "a-b" {%[a-]}
t scan "]]x" {%[]]}
t scan "abc" {%n%s%n}
t scan "12 34" {%*d %d}
t scan "12 34" {%2$d %1$d}
t scan "12 34" {%2$d %1$d} a b
puts "$a $b"
t scan "abc" {%2$s}
t scan "x 5" "x %d"
t scan "y 5" "x %d"
t scan "5%" "%d%%"
t scan "1.5e" "%f%s"
t scan "inf" "%f"
t scan "   42" "%d"
t scan "\u00e9t\u00e9" "%c%c"
