puts [expr {"abc"}]
puts [expr {{a b}}]
set x 0x10
puts [expr {$x}]
set y " 12 "
puts "<[expr {$y}]>"
puts [expr {"1.50"}]
puts [expr {"true"}]
puts [expr 010]
