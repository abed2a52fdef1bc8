proc p {} { return -code error "plain" }
catch p
puts $::errorInfo
proc q {} { return -code error -errorinfo "given info" "msg" }
catch q m
puts "$m|$::errorInfo"
