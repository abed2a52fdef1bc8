proc p {} { expr {[q] + 1} }
catch p
puts $::errorInfo
