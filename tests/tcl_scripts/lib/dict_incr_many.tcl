set d {}
for {set i 0} {$i < 5000} {incr i} {
    dict incr d [expr {$i % 10}]
}
puts $d
dict incr d 0 -500
puts [dict get $d 0]
set big {}
for {set i 0} {$i < 300} {incr i} { dict set big k$i $i }
puts [dict size $big]
puts [dict get $big k299]
puts [lrange [dict keys $big] 0 4]
