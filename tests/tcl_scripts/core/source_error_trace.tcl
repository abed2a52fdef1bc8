set f [open sourced_err.tmp w]
puts $f {set a 1}
puts $f {error "in sourced file"}
close $f
catch {source sourced_err.tmp} m
puts $m
puts $::errorInfo
file delete sourced_err.tmp
