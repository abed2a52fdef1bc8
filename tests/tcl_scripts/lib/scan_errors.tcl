proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t scan
t scan a
t scan a %q
t scan a %
t scan 1 "%d %d" x
t scan "1 2" "%d" x y
t scan 1 {%1$d %d}
t scan 1 {%1$d %1$d} x
t scan 1 {%2$d} x
t scan 1 {%[abc}
t scan abc %5c
t scan abc %ls
t scan -1 %llu
