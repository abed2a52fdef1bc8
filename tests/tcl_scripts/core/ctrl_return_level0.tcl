puts [return -level 0 "immediate"]
proc p {} { set x [return -level 0 inner]; return "after $x" }
puts [p]
