proc inner {} { error "deep" }
proc outer {} { if {[catch inner m]} { error "rethrown: $m" $::errorInfo } }
catch outer m
puts $m
puts $::errorInfo
