# clock add and free-form relative items by clock.tcl's own calendar: AddMonths adds
# the years to the era's year (so before 1 CE they count backwards), C ints for the
# year and the Julian day, Julian dates before the C locale's change date (1582)
proc t {args} {
  if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}
  puts "[list $args] -> <$r>"
}
foreach base {0 -12219292800 -12219292801 -13000000000 -62135596800 -62135596801 -70000000000 -184068739526400 253402300799} {
  foreach {n u} {1 month 12 months 1 year -1 year 13 months 100 years 1000000 years 100000000 years
                 2147483647 months 2147483648 months -3000000000 years 3000000000 years
                 1 day 4000000000 days 1000000000000 days 1 week -5 weeks 3600 seconds 1 weekday 1 fortnight} {
    t clock add $base $n $u -gmt 1
  }
}
foreach s {"1000000000000 year" "1000000000000 month" "1000000000000 12 months" "1582-10-04 +1 day"
           "1582-10-15 -1 day" "1582-02-28 +1 year" "1700-02-28 +1 year" "1700-03-01 -1 month"
           "0001-01-01 -1 year" "0002-03-01 -1 year -1 month" "99999999 +1 year"} {
  t clock scan $s -base 0 -gmt 1
}
t clock add 0 1 month 1 day -timezone :UTC
t clock add 0 1 year -timezone +0530
t clock add 0 1 year -timezone :America/New_York
# a named zone past datetime's years: its rules repeat every 400 years; before its
# first entry, that entry (local mean time); an empty zone name is no zone for add
foreach n {100000 -100000 -2000000000} {
  t clock add 0 $n years -timezone :America/New_York
  t clock add 15552000 $n years -timezone :Europe/Berlin
}
t clock add 0 1 day -timezone {}
# a zone file's rules stop at 2099: standard time from 2100 on, in format and scan too
foreach y {2099 2100 2150} {
  foreach z {:Europe/Berlin :America/New_York :Australia/Sydney} {
    set s [clock scan "$y-07-01 12:00" -format {%Y-%m-%d %H:%M} -timezone $z]
    puts "$y $z $s [clock format $s -format {%H:%M %z %Z} -timezone $z] [clock scan "$y-07-01 12:00" -timezone $z]"
  }
}
