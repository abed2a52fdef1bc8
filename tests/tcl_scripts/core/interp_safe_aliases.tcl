# a safe child: clock, min and max are aliases to its parent (B18), in hash order
set i [interp create -safe]
puts [interp eval $i {clock format 0 -gmt 1}]
puts [interp eval $i {expr {min(3,2)+max(1,5)}}]
puts [interp eval $i {::tcl::mathfunc::min 4 3}]
puts [catch {interp eval $i {clock}} m] 
puts $m
set j [interp create -safe x]
interp create -safe {x y}
puts [interp aliases {x y}]
puts [interp target {x y} clock]
puts [interp eval $i {info commands clock}]
interp delete $i
