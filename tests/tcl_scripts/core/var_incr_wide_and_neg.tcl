set x -5
incr x -5
puts $x
set y 0
incr y 0x10
puts $y
set z 10
catch {incr z 0x} m; puts $m
