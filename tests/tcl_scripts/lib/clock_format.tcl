proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

foreach t {0 86399 951782400 1000000000 1234567890 1700000000 -86400 2147483648} {
  puts [clock format $t -gmt 1]
  puts [clock format $t -format "%Y-%m-%d %H:%M:%S %a %A %b %B %d %e %j %y %C" -gmt 1]
  puts [clock format $t -format "%I %l %k %p %P %u %w %U %W %V %G %g %s %%" -gmt 1]
  puts [clock format $t -format "%D|%T|%R|%x|%X|%c|%r|%h|%n|%t|%z|%Z|%+|%J" -gmt 1]
  puts [clock format $t -format "%Ey %Od %EY %N %Q" -gmt 1]
}
puts [clock format 0 -format "%Y %Z %z" -timezone :UTC]
puts [clock format 0 -format "%H:%M %Z %z" -timezone +0530]
puts [clock format 0 -format "%H:%M %z" -timezone -0800]
t clock format 0 -format
t clock format x
t clock format 0 -bogus 1
t clock format 0 -timezone :No/Where
t clock format
