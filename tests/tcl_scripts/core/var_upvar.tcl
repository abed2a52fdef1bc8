proc inc {name} { upvar $name v; incr v }
set a 1
inc a
puts $a
proc setit {name val} { upvar 1 $name v; set v $val }
setit b 7
puts $b
proc lvl2 {} { set loc 1; lvl3; return $loc }
proc lvl3 {} { upvar 1 loc l; incr l 10; upvar #0 gl g; set g top }
puts [lvl2]
puts $gl
proc arr {name} { upvar $name a; set a(k) v; array size a }
puts [arr myarr]
puts $myarr(k)
catch {upvar} m; puts $m
proc bad {} { upvar 5 x y }
catch bad m; puts $m
proc exists {} { set y 1; upvar 1 a y }
catch exists m; puts $m
proc un {} { upvar 1 a x; unset x }
un
puts [info exists a]
