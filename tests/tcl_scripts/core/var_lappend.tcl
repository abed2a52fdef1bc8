set l {}
lappend l a
lappend l {b c} d
puts $l
puts [llength $l]
puts [lappend new x y]
set copy $l
lappend l e
puts $copy
puts $l
catch {lappend} m; puts $m
set bad "a {b"
catch {lappend bad c} m; puts $m
puts [lappend l]
set arr(k) {1 2}
lappend arr(k) 3
puts $arr(k)
for {set i 0} {$i < 5} {incr i} { lappend acc $i }
puts $acc
