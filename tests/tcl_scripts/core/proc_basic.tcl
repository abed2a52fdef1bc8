proc add {a b} { expr {$a + $b} }
puts [add 1 2]
proc noret {} { set x 5 }
puts [noret]
proc empty {} {}
puts "\[[empty]\]"
proc early {x} { if {$x} { return yes }; return no }
puts [early 1][early 0]
