# clock scan -base: clock.tcl's 'string is wide -strict' test, its own error with errorCode NONE
foreach b {0f x 0x 12 " 12 " 9223372036854775807 9223372036854775808 -9223372036854775808 0x10 1e3} { puts "[list $b] [catch {clock scan 12:00 -base $b -gmt 1} m o] $m [dict get $o -errorcode]" }
