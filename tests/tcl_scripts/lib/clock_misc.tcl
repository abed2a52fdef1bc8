proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s [clock seconds]
puts [expr {$s > 1600000000}]
puts [expr {[clock milliseconds] / 1000 - $s <= 2}]
puts [expr {[clock microseconds] / 1000000 - $s <= 2}]
puts [string is integer [clock clicks]]
puts [string is wideinteger [clock clicks -milliseconds]]
puts [string is wideinteger [clock clicks -microseconds]]
t clock add 0 1 day -gmt 1
t clock add 0 1 week 2 hours -gmt 1
t clock add 0 1 month -gmt 1
t clock add 0 -1 year -gmt 1
t clock add 2592000 1 month -gmt 1
t clock add 0 10 minutes 30 seconds -gmt 1
t clock add 0 1 fortnight
t clock scan "2020-01-02 03:04:05" -gmt 1
t clock scan "2020-01-02" -gmt 1
t clock scan "2020-01-02T03:04:05" -gmt 1
t clock scan "01/02/2020" -gmt 1
t clock scan "2021-12-31 23:59" -format "%Y-%m-%d %H:%M" -gmt 1
t clock scan "15/03/1999" -format "%d/%m/%Y" -gmt 1
t clock scan "1700000000" -format "%s" -gmt 1
t clock scan "junk" -gmt 1
t clock seconds x
t clock
t clock bogus
