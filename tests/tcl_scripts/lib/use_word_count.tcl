set text "the quick brown fox jumps over the lazy dog the end"
set counts {}
foreach w [split $text] { dict incr counts $w }
foreach k [lsort [dict keys $counts]] { puts "$k [dict get $counts $k]" }
set byfreq [lsort -stride 2 -index 1 -integer -decreasing $counts]
puts [lrange $byfreq 0 3]
puts [dict size $counts]
