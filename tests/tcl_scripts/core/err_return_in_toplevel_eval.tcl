puts [eval {return -level 0 val}]
set r [catch {eval {return inner}} m]
puts "$r $m"
