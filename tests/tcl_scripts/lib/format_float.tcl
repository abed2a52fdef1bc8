proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

foreach f {%f %e %E %g %G %.2f %.0f %#.0f %10.3f %-10.3f| %+.1e %010.2f %.10g %#g %.3e {% f} %G} {
  set r {}
  foreach v {0 1 -1 3.14159 1e10 1e-10 123456789.123 0.5 1.5 2.5 -0.0 1e300 inf -inf} {
    lappend r [format $f $v]
  }
  puts "$f: $r"
}
