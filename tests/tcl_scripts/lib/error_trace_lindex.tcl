set l {a b c}
puts [lindex $l 1]
lindex $l 1 2 x
