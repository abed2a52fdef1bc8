catch {eval {set x {a}b}} m
puts $m
catch {eval {set x "a"b}} m
puts $m
