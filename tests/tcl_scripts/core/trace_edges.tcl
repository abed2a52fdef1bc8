# traces that change what they trace: deleting the command, removing traces,
# unsetting, and expr reading a traced variable (read traces only)
proc tr args {global log; lappend log $args}
proc foo {} {return ok}
trace add execution foo enter {rename foo {};#}
puts [catch foo m]$m
puts [list [info commands foo]]
proc bar {} {return ok}
trace add execution bar enter {trace remove execution bar enter {trace remove execution bar enter};#}
trace add execution bar enter {trace remove execution bar enter {trace remove execution bar enter {trace remove execution bar enter};#};#}
puts [catch bar m]$m
puts [list [trace info execution bar]]
set a(1) 1; set a(2) 2
trace add variable a unset tr
set log {}
array unset a
puts $log
trace add variable c write {trace remove variable c write {trace remove variable c write};#}
trace add variable c write {trace remove variable c write {trace remove variable c write {trace remove variable c write};#};#}
set c 1
puts [list [trace info variable c]]
proc lv {} {set x 1; trace add variable x unset {tr lv}; unset x; set x 2; return $x}
set log {}; puts [lv]; puts $log
trace add variable d {read write} tr
set d 5
set log {}
puts [expr {$d + 1}]
puts [expr {$d * 2}]
puts [string length $d]
puts $log
