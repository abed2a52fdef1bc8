proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict for {k v} {a 1 b 2 c 3} { puts "$k -> $v" }
t dict for {k v} {a 1 b 2 c 3} { if {$k eq "b"} continue; puts $k }
t dict for {k v} {a 1 b 2 c 3} { if {$k eq "b"} break; puts $k }
t dict for {k v} {} { puts never }
t dict for {k} {a 1} {}
t dict for {k v} {a} {}
t dict for {k v} {a 1}
proc first {d} { dict for {k v} $d { return $k }; return none }
t first {x 1 y 2}
t first {}
t dict map {k v} {a 1 b 2} { expr {$v * 10} }
t dict map {k v} {a 1 b 2 c 3} { if {$v == 2} continue; set v }
t dict map {k v} {a 1 b 2 c 3} { if {$v == 2} break; set v }
t dict map {k v} {a 1} { set k new; set v }
t dict map {k} {a 1} {}
