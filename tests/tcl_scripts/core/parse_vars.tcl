set a 5
set {b c} 6
puts $a${b c}
set arr(x) 7
set arr(y z) 8
set i x
puts $arr($i) $arr(x)
puts $arr(y\ z)
set ::g 9
puts $::g
puts "$a."
puts "$a-$a"
puts $a:b
puts "x$"
puts "$ a"
