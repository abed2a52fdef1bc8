foreach base {0 951782400 1234567890 1700000000} {
foreach s {"next monday" "last friday" "sunday" "this week" "last month" "next year" "3 weeks ago" "+2 fortnights" "1 year" "2020-02-29 +1 year" "2021-01-31 +1 month" "Feb 29, 2024" "29 Feb 2024" "12/31/99" "1/2/03" "23:59:59" "12:00 am" "12:00 pm" "jan 1 2000 12:00" "tomorrow 10:00" "yesterday 23:00" "10:00 tomorrow" "2 days 3 hours" "+1 week 2 days" "friday 13:00" "tue" "thursday" "now +1 hour" "Dec 25 2000 10:00:00"} {
  if {[catch {clock scan $s -base $base -gmt 1} r]} {set r "ERR $r"}
  puts "$base $s -> $r"
}}
