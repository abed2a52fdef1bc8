proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t scan "2024-03-15" "%d-%d-%d"
t scan "12:34:56" "%d:%d:%d" h m s
puts "$h $m $s"
t scan "rgb(10,20,30)" "rgb(%d,%d,%d)"
t scan "name=value" {%[^=]=%s}
t scan "  hex: 0xFF" " hex: %x"
t scan "3.14159" "%4f"
t scan "ABC" "%c%c%c"
t scan "1 2 3 4" "%d %*d %d %*d"
t scan "x" "%d"
t scan "-" "%d"
t scan "1e5" "%d%s"
t scan "1e5" "%f"
t scan "0x10" "%i"
t scan "010" "%i"
t scan "010" "%d"
t scan "0b11" "%i"
t scan "12" "%o"
t scan "zz" "%x"
