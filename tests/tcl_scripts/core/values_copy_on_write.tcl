set a {1 2}
set b $a
lappend a 3
puts "$a | $b"
set l [list x]
set outer [list $l]
lappend l y
puts "$l | $outer"
proc p {lst} { lappend lst z; return $lst }
set orig {q}
puts "[p $orig] | $orig"
set arr(k) {1}
set copy $arr(k)
lappend arr(k) 2
puts "$arr(k) | $copy"
set d [dict create k 1]
set d2 $d
dict incr d k
puts "$d | $d2"
set s abc
set t $s
append s def
puts "$s | $t"
set big {}
for {set i 0} {$i < 1000} {incr i} { lappend big $i }
set snap $big
lappend big end
puts "[llength $big] [llength $snap] [lindex $snap end] [lindex $big end]"
set str ""
for {set i 0} {$i < 1000} {incr i} { append str . }
set s2 $str
append str !
puts "[string length $str] [string length $s2]"
