# counts and sizes read as Tcl reads them, checked before allocating (issue 18)
foreach s {
  {time {set x 1} 18446744073709551616}
  {time {set x 1} 9223372036854775807000}
  {time {set x 1} 4294967296}
  {time {set x 1} -5}
  {time {set x 1} abc}
  {format %999999999999d 1}
  {format %999999999999d}
  {format %2147483648d 1}
  {format %.2147483648f 1}
  {format %.99999999999s abc}
  {format %*d 99999999999 1}
  {format %.*f 4294967296 1}
  {lrepeat 99999999999 x}
  {lrepeat 2147483648 x}
  {lrepeat -1 x}
  {string repeat x 99999999999}
  {string repeat x 2147483648}
  {string repeat x -1}
  {after 99999999999999999999}
  {after 9223372036854775808}
  {after 18446744073709551615}
  {after -1}
  {clock add 0 99999999999999999999 seconds}
  {clock add 0 9223372036854775807 days}
  {clock add 0 4294967295 seconds -gm 1}
  {clock add 0 1 seconds -bogus 1}
  {set :: 1}
  {set ::: 1}
  {set a:: 1}
  {string index abcdef 9223372036854775808}
  {lindex {a b} 9223372036854775808}
  {string range abc 0 9223372036854775808}
  {lrange {a b} 0 99999999999999999999}
  {binary scan abc a99999999999 v}
  {incr x 99999999999999999999999}
  {expr {1<<99999999999}}
  {expr {wide(2**64)}}
}  {
  set x 1; set ::errorCode NONE
  set r [catch $s m]
  puts "$s -> $r [list $m] $::errorCode"
}
set f [file tempfile path]
foreach o {99999999999999999999 9223372036854775807 9223372036854775808 -1 -99999999999999999999 abc} {
  set r [catch {seek $f $o} m]
  puts "seek $o -> $r [list [string map [list $f CHAN] $m]] $::errorCode"
}
close $f
file delete $path
