puts [info exists x]
set x 1
puts [info exists x]
set a(k) 1
puts [info exists a] [info exists a(k)] [info exists a(j)]
proc p {} { info exists x }
puts [p]
proc q {} { global x; info exists x }
puts [q]
