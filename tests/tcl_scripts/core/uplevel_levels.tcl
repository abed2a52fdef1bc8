proc a {} { set v a; b }
proc b {} { set v b; c }
proc c {} { list [uplevel 1 {set v}] [uplevel 2 {set v}] [uplevel #1 {set v}] [uplevel #2 {set v}] }
puts [a]
