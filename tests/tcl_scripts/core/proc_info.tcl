proc p {a {b 2} args} { return body }
puts [info args p]
puts [info body p]
puts [info default p b v] $v
puts [info default p a v] "<$v>"
catch {info default p zz v} m; puts $m
catch {info args nosuch} m; puts $m
catch {info body set} m; puts $m
puts [info procs p]
puts [lsort [info procs p*]]
