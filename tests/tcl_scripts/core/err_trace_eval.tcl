catch {eval {error inside}} m
puts $::errorInfo
set script "set a 1\nerror two"
catch {eval $script}
puts $::errorInfo
catch {uplevel #0 {error up}}
puts $::errorInfo
