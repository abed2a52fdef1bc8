puts [info level]
proc p {a} { list [info level] [info level 0] [info level -0] }
puts [p x]
proc q {} { r 1 2 }
proc r {a b} { list [info level] [info level 1] [info level -1] }
puts [q]
catch {info level 5} m; puts $m
