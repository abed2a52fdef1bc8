proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d [dict create z 1 a 2 m 3]
dict set d a 9
dict set d b 0
puts $d
puts [dict keys $d]
dict unset d z
puts $d
dict set d z last
puts $d
set d2 [dict merge {k 1 j 2} {j 3 i 4}]
puts $d2
puts [dict get [dict create {a b} {c d}] {a b}]
puts [dict create "" empty "x y" spaced]
puts [list [dict create a {1 2}] [dict create {} {}]]
