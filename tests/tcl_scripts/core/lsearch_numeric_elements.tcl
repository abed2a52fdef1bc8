# lsearch -exact/-sorted -integer and -real read the pattern and every element they
# look at as Tcl does (Tcl_GetWideIntFromObj, Tcl_GetDoubleFromObj): a bad one is an
# error, NaN too (TCL VALUE DOUBLE NAN); string compare/equal -length is a C int
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t lsearch -exact -integer {3 18446744073709551616 1} 18446744073709551616
t lsearch -exact -integer {3 18446744073709551618 1} 1
t lsearch -exact -integer {3 18446744073709551618 1} 3
t lsearch -exact -integer {3 x 1} 3
t lsearch -exact -integer {3 x 1} 1
t lsearch -exact -integer {3 1.5 1} 1
t lsearch -exact -integer -all {3 18446744073709551615 -1} -1
t lsearch -exact -integer -all {3 9223372036854775808 -9223372036854775808} -9223372036854775808
t lsearch -exact -integer {1 2} x
t lsearch -exact -integer {1 2} 4294967298
t lsearch -exact -integer -not {1 x} 1
t lsearch -exact -integer -not {1 x} 2
t lsearch -exact -integer -all -not {1 x 1} 1
t lsearch -exact -real {1 x} 1
t lsearch -exact -real {1 x} 2
t lsearch -exact -real {1 1e400} 1e400
t lsearch -exact -real {1 nan} nan
t lsearch -sorted -integer -all {1 2 2 x} 2
t lsearch -sorted -integer -all {1 2 2 3} 2
t lsearch -sorted -integer {1 2 2 3} 18446744073709551615
t lsearch -sorted -integer {-1 2 2 3} 18446744073709551615
t lsearch -sorted -integer -all {-1 2 2 3} 18446744073709551615
t lsearch -sorted -real -all {1 2 2 x} 2
t lsearch -exact -integer -inline {1 0x1 01} 1
t lsearch -exact -integer -index 0 {{1 a} {x b} {2 c}} 2
foreach c {{lsearch -exact -real {1 nan} nan} {lsort -real {1 nan}} {lsearch -exact -real {1 x} 2} {lsearch -exact -integer {1 x} 2}
           {string compare -length x a b} {string equal -length 1.5 a b} {string equal -length 4294967296 a b}} {
  catch $c m o; puts "$c: $m [dict get $o -errorcode]"
}
t string compare -length 18446744073709551616 a b
t string compare -length 4294967295 abc abd
t string equal -length -4294967295 abc abd
t string equal -length 4294967297 abc abd
