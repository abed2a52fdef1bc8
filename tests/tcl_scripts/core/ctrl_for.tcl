for {set i 0} {$i < 3} {incr i} { puts $i }
for {set i 0} {$i < 10} {incr i} { if {$i == 2} continue; if {$i == 4} break; puts i=$i }
set r [for {set j 0} {$j < 2} {incr j} {}]
puts "r=$r j=$j"
catch {for} m; puts $m
catch {for {} {} {}} m; puts $m
for {set k 0} {$k < 3} {incr k; if {$k == 2} break} { puts k=$k }
