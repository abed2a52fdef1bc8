puts [eval {set a 1}]
puts [eval set b 2]
puts [eval [list set c "x y"]]
puts $c
set cmd {expr {1+1}}
puts [eval $cmd]
puts [eval {set d 1} {;} {set e 2}]
eval {}
puts [eval list a {b c} d]
