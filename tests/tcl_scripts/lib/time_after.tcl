proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

puts [regexp {^\d+ microseconds per iteration$} [time {set x 1}]]
puts [regexp {^[0-9.e+-]+ microseconds per iteration$} [time {set x 1} 10]]
t time {set x 1} 0
t time {set x 1} -3
set n 0
time {incr n} 5
puts $n
t time {error boom}
t time
t time a b c
t time {set x} x
t after 1
t after 0
t after -5
t after
t after bogus
set id [after 10000 {puts never}]
t after info $id
after cancel $id
t after info
t after info $id
set id2 [after idle {puts never}]
after cancel {puts never}
t after info
t after cancel
