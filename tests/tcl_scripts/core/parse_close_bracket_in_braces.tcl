puts [list {]} a]
puts [string length [set x {[}]]
