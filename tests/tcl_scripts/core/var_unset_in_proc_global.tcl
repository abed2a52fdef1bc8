set g 1
proc p {} { global g; unset g }
p
puts [info exists g]
proc q {} { global g; set g again }
q
puts $g
