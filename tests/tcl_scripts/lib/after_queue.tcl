proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t after info
set a [after 5000 {puts a}]
set b [after 6000 {puts b}]
set c [after idle {puts c}]
t llength [after info]
t lindex [after info $a] 1
t lindex [after info $c] 1
t lindex [after info $b] 0
after cancel $a
t llength [after info]
after cancel {puts b}
t llength [after info]
after cancel $c
t after info
t after cancel nothing
t after 2
