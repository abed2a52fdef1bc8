proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict
t dict bogus
t dict g {a 1} a
t dict ge {a 1} a
t dict info
t dict keys
t dict values
t dict size
t dict exists
t dict incr d
t dict append
t dict lappend d
t dict unset d
t dict remove
t dict map {k v} {a 1}
t dict update d
t dict with
t dict get "a {b" a
