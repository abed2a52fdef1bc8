foreach s {"now" "today" "tomorrow" "yesterday" "+1 day" "1 day ago" "next week" "2 hours" "-3 minutes" "2020-01-02 +1 month" "noon" "midnight" "monday" "10:30" "10:30pm" "1:02:03 am" "Jan 5" "5 Jan 2020" "January 5, 2020" "2020-01-05 10:00:00 +1 day" "20200105" "20200105T101112" "12/25" "tuesday next week"} {
  if {[catch {clock scan $s -base 1700000000 -gmt 1} r]} {set r "ERR $r"}
  puts "$s -> $r"
}
