proc p {} { error msg "my custom info" }
catch p
puts $::errorInfo
catch {error a "" b}
puts $::errorCode
puts $::errorInfo
