set i 0
while {$i < 5} { incr i }
puts $i
set i 0
while 1 { incr i; if {$i > 3} break }
puts $i
set i 0; set s 0
while {$i < 10} { incr i; if {$i % 2} continue; incr s $i }
puts $s
puts [while 0 {}]
catch {while} m; puts $m
catch {while 1} m; puts $m
catch {while {$nope} {}} m; puts $m
