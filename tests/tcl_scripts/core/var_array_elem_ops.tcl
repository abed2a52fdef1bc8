set a(1) one
set a(2) two
foreach k [lsort [array names a]] { puts "$k=$a($k)" }
set i 1
puts $a($i)
catch {puts $a(3)} m; puts $m
set a(x\ y) sp
puts $a(x\ y)
incr cnt(a)
incr cnt(a)
incr cnt(b)
puts [lsort [array get cnt]]
