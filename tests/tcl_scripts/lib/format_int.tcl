proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

foreach f {%d %i %u %x %X %o %b %ld %lld %lu %llx %hd %hx %5d %-5d| %05d %+d {% d} %.3d %#x %#X %#o %#b %#5x %-#6o| %+05d %08.3d} {
  set r {}
  foreach v {0 7 -7 255 65535 -65536 2147483648 -2147483649 9223372036854775807 -9223372036854775808 18446744073709551616} {
    lappend r [format $f $v]
  }
  puts "$f: $r"
}
