set d {a 1}
puts [dict get $d a]
dict get $d nokey
