set s ""
for {set i 0} {$i < 50} {incr i} { append s $i, }
puts [string length $s]
puts [string range $s 0 20]
set l {}
for {set i 0} {$i < 20} {incr i} { lappend l "item $i" }
puts [llength $l]
puts [lindex $l 19]
