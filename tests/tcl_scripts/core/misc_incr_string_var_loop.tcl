set x "5"
for {set i 0} {$i < 3} {incr i} { incr x }
puts $x
set y 007
incr y
puts $y
