# upvar's level words and links (re-pointed, refused, to elements) against tclsh
proc show {script} { set r [catch {uplevel 1 $script} m]; puts "$script -> $r {$m}" }
set g 1; array set garr {a 1}
proc p1 {} { upvar g x; upvar g x; set x }
proc p2 {} { set x 1; upvar g x }
proc p3 {} { upvar g x; upvar garr x; array names x }
proc p4 {} { global g; upvar garr g }
proc p5 {} { upvar garr(a) e; set e 5; upvar garr(b) f; set f 6; list $e $f }
proc p6 {} { upvar 0 a b; set b 1; set a }
proc p7 {} { upvar 0 a a }
proc p8 {} { upvar #0 g; }
proc p9 {} { upvar #1 g x }
proc p10 {} { upvar -1 g x }
proc p11 {} { upvar 2 g x }
proc p12 {} { upvar g x(1) }
proc p13 {} { upvar g ::other; set ::other }
proc p14 {} { variable v; upvar g v }
proc p15 {} { upvar nosuch x; info exists x }
proc p16 {} { upvar nosuch x; set x 3 }
proc p17 {} { global g; unset g; set g 7 }
foreach c {p1 p2 p3 p4 p5 {array get garr} p6 p7 p8 p9 p10 p11 p12 p13 p14 p15 p16 {set nosuch} p17 {set g}
  {upvar} {upvar 1} {upvar a b c d e} {upvar #0 g y; set y} {global} {global a(b)} {variable}} { show $c }

foreach lv {a -1 -0 +1 1.0 0x1 01 { 1} #a #-1 #1 2} {
  proc p {} "upvar [list $lv] g x; return ok"
  set r1 [catch p m1]
  set r2 [catch [list upvar $lv g y] m2]
  set r3 [catch [list uplevel $lv {set g}] m3]
  proc q {} "uplevel [list $lv] {set g}"
  set r4 [catch q m4]
  puts "[list $lv]: proc $r1 {$m1} | global $r2 {$m2} | uplevel-global $r3 {$m3} | uplevel-proc $r4 {$m4}"
}
