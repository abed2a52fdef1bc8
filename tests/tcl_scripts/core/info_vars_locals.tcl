proc p {a b} { set c 1; lsort [info locals] }
puts [p 1 2]
proc q {} { global gx; set l 1; lsort [info vars] }
set gx 1
puts [q]
proc r {} { set abc 1; set abd 2; set x 3; lsort [info locals ab*] }
puts [r]
set zz1 1; set zz2 2
puts [lsort [info globals zz*]]
puts [lsort [info vars zz*]]
