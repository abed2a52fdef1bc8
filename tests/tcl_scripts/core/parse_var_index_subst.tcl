set k 3
set a(3) three
set a(k3) kthree
puts $a($k)
puts $a(k$k)
puts $a([expr {1+2}])
set n(1,2) yes
set i 1; set j 2
puts $n($i,$j)
