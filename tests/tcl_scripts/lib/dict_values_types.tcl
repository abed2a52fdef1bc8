proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d [dict create a 1 b {x y} c "" d {{nested list}}]
t dict get $d b
t llength [dict get $d b]
t dict get $d c
t dict get $d d
t dict values $d
t string length $d
set e [dict create "key with space" v1 "" emptykey]
t dict get $e "key with space"
t dict get $e ""
t dict keys $e
t dict create a b c
t dict create {*}{x 1 y 2}
