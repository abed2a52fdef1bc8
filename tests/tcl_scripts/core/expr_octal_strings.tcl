# strings like 08 are invalid octal numbers, not doubles (issue 16)
foreach s {{string is double 08} {format %f 08} {expr {double("08")}} {incr x 08} {expr {"0x" + 1}} {expr {"1e" + 1}} {expr {"08" * 1.0}} {expr {-"08"}} {expr {int("08")}} {expr {"08"<1}} {string is integer 08} {expr {"08" == 8}} {expr {!"08"}} {expr {"08" & 1}} {expr {abs("08")}} {lindex {a b} 08} {format %d 08} {expr {"1 " + 1}} {expr {"0b2"+1}} {expr {"0o9" + 1}} {expr {"09.1" + 1}}} {
  set x 1; set ::errorCode NONE
  puts "$s -> [catch $s m] [list $m] $::errorCode"
}
