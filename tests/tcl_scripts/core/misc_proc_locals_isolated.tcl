set x global
proc p {} { set x local; return $x }
puts [p]
puts $x
proc q {} { catch {set x} m; return $m }
puts [q]
