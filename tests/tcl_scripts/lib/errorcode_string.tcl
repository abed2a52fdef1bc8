proc e {args} { if {[catch {uplevel 1 $args} r o]} { puts "[list $args] -> $r | [dict get $o -errorcode]" } else { puts "[list $args] ok: $r" } }

e string bogus
e string index abc x
e string is bogus a
e string map {a} a
e format %d x
e format %q 1
e scan 1 %q
e regexp {(} a
e regsub {[} a b
