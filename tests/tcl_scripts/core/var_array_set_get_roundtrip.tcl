array set a [list k1 "v 1" k2 {v 2}]
array set b [array get a]
foreach k [lsort [array names b]] { puts "$k=$b($k)" }
array set a {k1 new}
puts $a(k1)
array set e {}
puts [array exists e] [array size e]
