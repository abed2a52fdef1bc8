set d [dict create a 1 b 2]
puts [llength $d]
foreach {k v} $d { puts "$k=$v" }
puts [lindex $d 1]
