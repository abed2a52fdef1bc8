puts [expr {"a" in {a b c}}] [expr {"d" in {a b c}}]
puts [expr {"a" ni {a b c}}] [expr {"d" ni {a b c}}]
set l {x {y z}}
puts [expr {"y z" in $l}]
puts [expr {1 in {1.0 2}}]
