proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

foreach c {alnum alpha ascii control digit graph lower print punct space upper wordchar xdigit} {
  set r {}
  foreach v {"" abc ABC a1 123 " " "\t" "!?" "_" "\u00e9" "\x01" "ab cd" ff} {
    lappend r [string is $c $v]
  }
  puts "$c $r"
}
