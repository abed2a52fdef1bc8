proc e {args} { if {[catch {uplevel 1 $args} r o]} { puts "[list $args] -> $r | [dict get $o -errorcode]" } else { puts "[list $args] ok: $r" } }

e dict get {a 1} b
e dict get {a 1 b} a
e dict bogus
e dict create a
e dict incr x
set s {a notint}
e dict filter {} bogus
