proc p {} { uplevel 1 {set x 42} }
p
puts $x
proc q {} { set x local; uplevel {set y $x} }
q
puts $y
proc r {} { s }
proc s {} { uplevel 2 {set z deep}; uplevel #0 {set w global} }
r
puts $z$w
proc t {} { uplevel 1 set u a b }
catch t m; puts $m
proc v {} { uplevel 1 [list set u2 "a b"] }
v
puts $u2
catch {uplevel 1 {set x}} m; puts $m
proc w {} { uplevel #5 {set x} }
catch w m; puts $m
puts [uplevel 0 {set x}]
