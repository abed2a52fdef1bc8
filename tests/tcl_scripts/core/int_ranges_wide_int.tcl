# Integer arguments read as Tcl reads them: lsort -integer and binary format's
# integers through Tcl_GetWideIntFromObj (64 bits of magnitude, wrapped to a
# signed 64-bit value; more is 'integer value too large to represent'),
# info level/frame through Tcl_GetIntFromObj (32 bits); binary format f of a
# value past a float's range (Inf too) is +-FLT_MAX (FormatNumber)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
proc h {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"} else { binary scan $r H* r }; puts "[list $args] -> <$r>" }
t lsort -integer {3 18446744073709551616 1}
t lsort -integer {3 99999999999999999999999 -99999999999999999999 1}
t lsort -integer {3 0x10000000000000000 1}
t lsort -integer {3 1e5 1}
t lsort -integer {3 9223372036854775808 1}
t lsort -integer -decreasing {3 18446744073709551615 1 -9223372036854775809}
t lsort -integer -unique {18446744073709551615 -1 1}
t lsort -integer -index 0 {{18446744073709551616 a} {1 b}}
t lsort -integer -index 0 {{9223372036854775808 a} {1 b}}
t lsort -integer [list 3 [expr {2**64}] 1]
t lsort -integer [list 3 [expr {2**63}] 1]
t lsearch -integer {3 18446744073709551616 1} 18446744073709551616
foreach n {1e40 1.5 18446744073709551616 0x10000000000000000 -18446744073709551616 4294967296 -4294967296 7 -7} {
  t info level $n
  t info frame $n
  catch {info level $n} m o; puts [dict get $o -errorcode]
}
foreach f {c s S i I n w W m} {
  foreach v {18446744073709551616 18446744073709551615 -18446744073709551615 9223372036854775808 0x1ffffffffffffffff nan inf 1e40 1.5} {
    h binary format $f $v
  }
}
foreach f {f r R d q Q} {
  foreach v {1e400 inf -inf -1e300 3.5e38 3.4028235e38 -3.4028236e38 1e-50 nan} {
    h binary format $f $v
  }
}
