# lsort without -index/-stride/-unique/-indices sorts the elements by key directly (cmd_list): stability, errors, kinds
puts [lsort -integer {5 3 010 0x3 -2 3}]
puts [lsort -integer -decreasing {5 3 0x3 -2 3 5}]
proc p {} { set l {}; for {set i 0} {$i < 20} {incr i} { lappend l [expr {($i * 7) % 11}] }; lsort -integer $l }
puts [p]
puts [lsort -real {1.5 1 0x2 1e0 -3}]
puts [lsort -real -decreasing {1.5 1 1.0 1e0 -3}]
puts [lsort -dictionary {a10 a9 A9 b1 a09}]
puts [lsort -nocase {b A a B c}]
puts [lsort -nocase -decreasing {b A a B c}]
puts [lsort {b A a B c}]
catch {lsort -integer {1 2 x 3 y}} m; puts $m
catch {lsort -real {1 2 x}} m; puts $m
puts [lsort -integer {}]
