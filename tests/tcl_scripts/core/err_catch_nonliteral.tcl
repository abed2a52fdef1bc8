set script {error "dyn"}
puts [catch $script m]
puts $m
puts [catch "set x 5" m]
puts $m
