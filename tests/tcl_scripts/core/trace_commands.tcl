# command traces (rename, delete) and execution traces (enter, leave, steps)
proc tr {args} {global log; lappend log [list {*}$args [info level]]}
proc foo {a} {return [expr {$a*2}]}
trace add execution foo enter {tr 1}
trace add execution foo enter {tr 2}
trace add execution foo leave {tr 3}
set log {}; puts [foo 3]; puts $log
puts [trace info execution foo]
trace remove execution foo enter {tr 1}
puts [trace info execution foo]
trace add command foo {rename delete} {tr c}
puts [trace info command foo]
set log {}; rename foo bar; rename bar {}; puts $log

# leave sees errors and other codes
proc bad {} {error oops}
trace add execution bad leave tr
set log {}; catch bad; puts $log
proc brk {} {return -code break}
trace add execution brk leave tr
set log {}; catch brk; puts $log

# an error in an enter trace stops the command; in a leave trace replaces the result
proc f x {return $x}
trace add execution f enter {error stop ;#}
puts [catch {f 1} m]$m
puts $errorInfo
trace remove execution f enter {error stop ;#}
trace add execution f leave {error after ;#}
puts [catch {f 1} m]$m
puts $errorInfo

# a traced built-in that is compiled inline
proc g {} {set v 1; incr v; return $v}
trace add execution incr enter tr
set log {}; puts [g]; puts $log
trace remove execution incr enter tr

# step traces see every command inside, at any depth
proc inner {} {set q 5}
proc outer {} {set p 1; inner; return $p}
trace add execution outer {enterstep leavestep} tr
set log {}; outer; foreach e $log {puts $e}

# redefining a proc deletes the old command
proc h {} {}
trace add command h delete tr
set log {}; proc h {} {}; puts $log
