# read traces on undefined variables and elements run once per read (and may create the value)
proc tr args {global log; lappend log $args}
trace add variable u read tr
puts [catch {set u} m]$m
puts [catch {set u} m]$m
proc p {} {global u; catch {set u}; catch {puts $u}}
p
puts $log
trace add variable arr read tr
array set arr {}
set log {}
catch {set arr(q)}
catch {set arr(q)}
puts $log
trace add variable lz read {set lz computed;#}
puts $lz
