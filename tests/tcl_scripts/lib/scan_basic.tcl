proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t scan "12 34" "%d %d"
t scan "12 34" "%d %d" a b
puts "$a $b"
t scan "abc 42" "%s %d"
t scan "3.5 -2e3" "%f %e"
t scan "ff 777 101" "%x %o %b"
t scan "0x1f 017 42" "%i %i %i"
t scan "hello" "%c"
t scan "hello world" "%s%c"
t scan "12abc" "%d%s"
t scan "abc" "%d"
t scan "" "%d"
t scan "" "%d" x
t scan "abc" "%d" x
t scan "1 2 3" "%d %d"
t scan "-12 +7" "%d %d"
t scan "99999999999999999999" "%d"
t scan "99999999999999999999" "%lld"
t scan "-1" "%u"
t scan "12345" "%3d%d"
t scan "abcdef" "%3s%s"
