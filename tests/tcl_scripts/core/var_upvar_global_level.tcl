set x 1
upvar 0 x y
puts $y
set y 5
puts $x
upvar #0 x z
puts $z
