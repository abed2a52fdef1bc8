set i 5
puts [incr i]
puts [incr i 10]
puts [incr i -20]
puts [incr new]
puts [incr new2 5]
set h 0x10
puts [incr h]
set s abc
catch {incr s} m; puts $m
catch {incr i abc} m; puts $m
catch {incr i 1.5} m; puts $m
catch {incr} m; puts $m
catch {incr a b c} m; puts $m
set big 9223372036854775807
puts [incr big]
set arr(x) 1
puts [incr arr(x)]
puts [incr arr(y)]
set f 1.0
catch {incr f} m; puts $m
