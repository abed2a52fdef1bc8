proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

foreach c {boolean true false integer wideinteger entier double list} {
  set r {}
  foreach v {"" 0 1 yes no on off true false tru abc 12 -12 " 12 " 0x1f 0b101 0o17 1.5 1e10 .5 2147483648 4294967296 9223372036854775808 18446744073709551616 "a b" "a \{b"} {
    lappend r [string is $c $v]
  }
  puts "$c $r"
}
t string is integer -strict ""
t string is alpha -strict ""
t string is bogus x
t string is int 12
t string is integer
t string is integer -bad 1
