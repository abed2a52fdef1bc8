puts a; puts b;; puts c
set x [set y 1; set z 2]
puts $x
