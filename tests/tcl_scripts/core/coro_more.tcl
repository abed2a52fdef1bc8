# coroutines with tailcall, yieldto errors, a collector loop, frames
puts [coroutine c9 apply {{} { tailcall string toupper tc }}]
puts [info commands c9]
proc t {} { yield 1; tailcall string toupper done }
coroutine c10 t
puts [c10]
catch {coroutine c11 apply {{} { yieldto nosuch 1 }}} m; puts "$m | $::errorCode"
proc w {} { set x [yield]; while {$x ne "end"} { lappend ::got $x; set x [yield [llength $::got]] }; return [join $::got ,] }
coroutine c12 w
foreach v {a b c} { puts -nonewline "[c12 $v] " }
puts [c12 end]
proc lvl {} { yield [info level]; yield [info frame] }
coroutine c13 lvl
puts [catch {uplevel 1 {info level}} m]$m
coroutine c14 apply {{} { set a 1; yield [uplevel 1 {info vars}] }}
puts [info exists c14]
puts [coroutine c15 apply {{} { catch {yield} m; return "m=$m" }}]
puts [c15 hi]
