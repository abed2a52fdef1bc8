set l [list "a\\b" "c\nd" "e f"]
puts [llength $l]
puts [lindex $l 0]
puts $l
