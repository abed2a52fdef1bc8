puts [set a 1]
puts [set a]
catch {set} m; puts $m
catch {set a b c} m; puts $m
catch {set nope} m; puts $m
set a(1) x
catch {set a} m; puts $m
catch {set a 2} m; puts $m
set s 1
catch {set s(1) 2} m; puts $m
catch {set s(1)} m; puts $m
catch {set a(2)} m; puts $m
