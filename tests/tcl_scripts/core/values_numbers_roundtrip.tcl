set x 0x10
puts $x
incr x
puts $x
set y 1.50
puts $y
puts [expr {$y + 0}]
set z [expr {3 * 1.0}]
puts $z
append z 5
puts $z
