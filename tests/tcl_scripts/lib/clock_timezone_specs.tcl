# -timezone by clock.tcl's SetupTimeZone: a fixed offset matched at the start only
# (the rest ignored, the whole spec its name), hh up to 99, POSIX TZ strings,
# and the messages and errorCodes of each branch that fails.
proc t {args} {
  if {[catch {uplevel 1 $args} r]} {set r "ERR $r | $::errorCode"}
  puts "[list $args] -> <$r>"
}
set f {%Y-%m-%d %H:%M:%S %z %Z}
foreach z {-08\{00 +05 +0530xyz -0800 +05:30 +053045 +05:30:45 +99 +2400 -9930 +12x
           EST+5 EST5 <+03>-3 <-0130>1:30 abc-2:30:15
           -1 -0:30 +0 +5 -08a -
           est Z foo No/Where America/Nowhere :No/Where :foo :Etc/GMT+5 :a..b
           :UTC :Etc/UTC UTC GMT :localtime} {
  t clock format 1700000000 -format $f -timezone $z
}
# the same zones in scan and add
foreach z {+2400 -9930 +0530xyz EST5 <+03>-3 :localtime} {
  t clock scan "2023-11-14 22:13:20" -format {%Y-%m-%d %H:%M:%S} -timezone $z
  t clock scan "2023-11-14 22:13:20" -timezone $z
  t clock add 1700000000 1 day 3 hours -timezone $z
  t clock format [clock add 1700000000 1 month -timezone $z] -format $f -timezone $z
}
# -gmt: clock format (C) takes any boolean value, numbers too; clock scan and add
# (clock.tcl) only a boolean word or 0/1 (string is boolean -strict)
foreach g {2 1e3081 0.0 yes on x} {
  t clock format 0 -format %H -gmt $g
  t clock scan 00:00 -base 0 -gmt $g
  t clock scan 00 -format %H -base 0 -gmt $g
  t clock add 0 1 day -gmt $g
}
