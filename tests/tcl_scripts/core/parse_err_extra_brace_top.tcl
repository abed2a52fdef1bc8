puts start
set x {a}b
puts notreached
