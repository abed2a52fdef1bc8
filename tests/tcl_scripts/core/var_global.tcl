set g 1
proc p {} { global g; incr g; return $g }
puts [p]
puts $g
proc q {} { global newg; set newg 5 }
q
puts $newg
proc r {} { global g h; set h [expr {$g * 2}] }
r
puts $h
global g
puts $g
catch {global} m; puts $m
namespace eval ns { variable x 4 }
proc s {} { global ns::x; return $x }
puts [s]
