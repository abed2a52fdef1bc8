proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

puts [dict info {}]
puts [dict info {a 1}]
set d {}
for {set i 0} {$i < 20} {incr i} { dict set d key$i $i }
puts [dict info $d]
puts [dict size $d]
