proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict lappend d k a
t dict lappend d k b c
t dict lappend d k {d e}
t dict get $d k
t llength [dict get $d k]
t dict append d s x
t dict append d s y z
t dict get $d s
set bad [list k "a \{b"]
t dict lappend bad k c
t dict append d
