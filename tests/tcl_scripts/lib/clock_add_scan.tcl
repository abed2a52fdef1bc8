proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set base [clock scan "2020-01-31 12:00:00" -gmt 1]
t clock format [clock add $base 1 month -gmt 1] -format "%Y-%m-%d %H:%M" -gmt 1
t clock format [clock add $base 1 year -gmt 1] -format "%Y-%m-%d" -gmt 1
t clock format [clock add $base -1 day -gmt 1] -format "%Y-%m-%d" -gmt 1
t clock format [clock add $base 3 hours 30 minutes -gmt 1] -format "%H:%M" -gmt 1
t clock format [clock add $base 2 weeks -gmt 1] -format "%Y-%m-%d" -gmt 1
t clock scan "2000-02-29" -gmt 1
t clock scan "1999-12-31 23:59:59" -gmt 1
t clock scan "12/25/2021" -gmt 1
t clock scan "2021-06-01" -format "%Y-%m-%d" -gmt 1
t clock scan "06/01/21" -format "%m/%d/%y" -gmt 1
t clock scan "10:30:15" -format "%H:%M:%S" -gmt 1 -base 0
t clock scan "Mar 3 2010" -format "%b %d %Y" -gmt 1
t clock scan "2021-13-01" -format "%Y-%m-%d" -gmt 1
t clock scan "abc" -format "%Y" -gmt 1
