set x abc
puts [expr {$x + 1}]
