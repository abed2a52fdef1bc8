array set a {abc 1 abd 2 xyz 3 a.c 4}
puts [lsort [array names a -glob ab*]]
puts [lsort [array names a -exact a.c]]
puts [lsort [array names a -regexp {^a.c$}]]
catch {array names a -bad x} m; puts $m
