puts [info patchlevel]
puts [info tclversion]
puts [info complete "set x \{"]
puts [info complete "set x {}"]
catch {info bogus} m; puts $m
catch {info} m; puts $m
catch {info exists} m; puts $m
puts [expr {[lsearch [info commands] set] >= 0}]
puts [info level]
