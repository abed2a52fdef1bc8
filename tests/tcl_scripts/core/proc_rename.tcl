proc p {} { return p }
rename p q
puts [q]
catch {p} m; puts $m
rename q {}
catch {q} m; puts $m
catch {rename nosuch x} m; puts $m
catch {rename nosuch {}} m; puts $m
proc a {} {}; proc b {} {}
catch {rename a b} m; puts $m
rename set _set
puts [info commands set]
_set y 2
puts [_set y]
rename _set set
puts [set y]
