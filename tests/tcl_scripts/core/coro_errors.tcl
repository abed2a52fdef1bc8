# coroutine errors and deletion, as tclsh 8.6
catch {yield} m; puts "$m | $::errorCode"
catch {yield 1 2} m; puts "$m | $::errorCode"
catch {yieldto} m; puts "$m | $::errorCode"
catch {coroutine c3} m; puts "$m | $::errorCode"
catch {info coroutine x} m; puts "$m | $::errorCode"
proc selfcall {} { yield; c4 }
coroutine c4 selfcall
catch {c4} m; puts "$m | $::errorCode"
puts "c4 left: [info commands c4]"
coroutine c5 apply {{} { yield 1; yield 2 }}
catch {c5 a b} m; puts "$m | $::errorCode"
rename c5 {}
puts "c5 left: [info commands c5]"
coroutine c6 apply {{} { try { yield 1 } finally { puts "cleanup c6" }; puts after }}
rename c6 {}
puts "deleted c6"
coroutine c7 apply {{} { catch { yield 1 } m o; puts "caught: $m"; yield 5; puts after }}
rename c7 {}
puts "deleted c7"
proc g {} { yield a; error oops }
proc h {} { g }
coroutine c3 h
catch {c3} m o; puts $m; puts [dict get $o -errorinfo]; puts "c3 left: [info commands c3]"
catch {coroutine c8 apply {{} { return -code error boom }}} m o
puts $m; puts [dict get $o -errorinfo]; puts [dict get $o -errorcode]
catch {coroutine c9 nosuchcmd} m; puts "$m | $::errorCode"
coroutine c10 apply {{} { yield [info coroutine]; rename [info coroutine] {}; puts "still running"; yield 3; puts "after" }}
puts [c10]
catch {c10} m; puts "c10: $m"
puts "c10 left: [info commands c10]"
proc k {} { yield 1; return -code return 5 }
coroutine c11 k
catch {c11} m o; puts "$m $o"
catch {coroutine c12 apply {{} {break}}} m; puts $m
coroutine c13 apply {{} { set r [yieldto string toupper abc]; puts "resumed with: $r"; set r [yieldto list 1 2]; puts "again: $r" }}
puts "after yieldto"
puts [c13 x y z]
catch {c13} m; puts "end: $m"
puts "c13 left: [info commands c13]"
coroutine c14 apply {{} { yield; error "late failure" }}
proc resumer {} { c14 }
catch {resumer} m o; puts $m; puts [dict get $o -errorinfo]
