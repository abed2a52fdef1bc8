proc p {{a 1} b} { return "$a $b" }
catch {p} m; puts $m
puts [p x y]
