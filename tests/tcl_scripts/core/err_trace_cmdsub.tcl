proc p {} { return [string length [nocmd]] }
catch p
puts $::errorInfo
catch {set x [expr {1 + [error sub]}]}
puts $::errorInfo
