set s abc
puts [append s def ghi]
puts [append new x]
puts [append s]
catch {append} m; puts $m
set a(1) q
append a(1) r
puts $a(1)
set n 12
append n 3
puts [expr {$n + 1}]
