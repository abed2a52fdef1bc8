set i 0; set j 10
while {$i < 5 && $j > 7} { incr i; incr j -1 }
puts "$i $j"
set k 0
while {[incr k] < 4} {}
puts $k
