set s 0
for {set i 0} {$i < 100} {incr i} { if {$i % 7 == 0 && $i > 10} { incr s $i } }
puts $s
set f 1.0
for {set i 0} {$i < 10} {incr i} { set f [expr {$f * 1.5}] }
puts $f
set str ""
foreach c {a b c} { if {$c ne "b"} { append str $c } }
puts $str
