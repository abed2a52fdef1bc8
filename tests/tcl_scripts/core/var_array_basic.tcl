array set a {x 1 y 2 z 3}
puts [array size a]
puts [lsort [array names a]]
puts [array exists a]
puts [array exists nope]
set s 1
puts [array exists s]
puts [lsort [array get a]]
puts [lsort [array names a {[xy]}]]
puts [array get a z]
array unset a x
puts [lsort [array names a]]
array unset a
puts [array exists a]
catch {array set b {1 2 3}} m; puts $m
catch {array bogus a} m; puts $m
catch {array} m; puts $m
puts [array size nope]
puts [array names nope]
catch {array set s {a b}} m; puts $m
