proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "hello big_world 42"
t string wordstart $s 0
t string wordstart $s 3
t string wordstart $s 5
t string wordstart $s 8
t string wordstart $s 100
t string wordend $s 0
t string wordend $s 5
t string wordend $s 7
t string wordend $s 16
t string wordend $s 100
t string wordend $s -3
t string wordstart $s end
t string wordend
