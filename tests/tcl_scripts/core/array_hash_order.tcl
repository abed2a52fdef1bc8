# array names / array get / searches / parray list the elements in Tcl's
# hash-table order (tclHash.c: 4 buckets, 4 times more at 3 entries per
# bucket, a new entry at the head of its chain), not in the order they were set
foreach keys {{2 10} {b a} {10 2 1 20 3} {x(1) y z} {{} a {a b} é ü 100}} {
  unset -nocomplain x
  foreach k $keys { set x($k) 1 }
  puts [array names x]
  puts [array get x]
}
unset -nocomplain x
for {set i 0} {$i < 60} {incr i} { set x(k$i) $i; if {$i in {11 12 47 48}} { puts [array names x] } }
puts [array names x]
puts [array names x k1*]
puts [array get x k5*]
set s [array startsearch x]
set seen {}
while {[array anymore x $s]} { lappend seen [array nextelement x $s] }
array donesearch x $s
puts $seen
unset -nocomplain y
set y(1) 1; set y(2) 2; unset y(1); set y(1) 1
puts [array names y]
array set z {one 1 two 2 three 3 four 4 five 5}
parray z
# a large array (the vectorised path): its order, and after more elements
unset -nocomplain big
for {set i 0} {$i < 3000} {incr i} { set big([expr {$i * 7919 % 3001}]x$i) 1 }
set names [array names big]
puts [llength $names]
puts $names
puts [string length [join $names]]
puts [expr {[join $names] eq [join [dict keys [array get big]]]}]
