# scan returns the number of variables assigned: suppressed fields and %n don't count,
# -1 only when the input ran out before any conversion (suppressed ones included)
puts [list [scan {   abc   def   } { %*c%s def } x] $x]
puts [list [scan {abc def} {%*s%n} x] $x]
puts [list [scan {+1238 -1239 123a} {%o%*s%o%*s%o} x y z] $x $y $z]
set x {}; set y {}
puts [list [scan {e1} %f%s x y] $x $y]
puts [list [scan {} %f x] [scan {+} %f x] [scan {.} %f x] [scan {x} %f x]]
puts [list [scan "1234567 234 567  " "%*3x %x %*o %4o" a b] $a $b]
set a {}; set b {}; set c {}
puts [list [scan "123456 test " "%*c%*s %s %s %s" a b c] $a $b $c]
puts [list [scan "  " "%*d%d" a] [scan "" "%*s"] [scan "12" "%*d"]]
puts [list [catch {scan {} {%2$s} x y} m] $m]
puts [scan {1 2} {%2$d %1$d}]
unset -nocomplain z; array set z {}; set y {}
puts [list [catch {scan {abc def ghi} {%s%s%s} x z y} msg] $msg $x $y]
