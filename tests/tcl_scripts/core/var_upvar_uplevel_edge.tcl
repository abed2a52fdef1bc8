proc a {} { set x 1; b; return $x }
proc b {} { uplevel 1 { incr x 10 } }
puts [a]
proc c {} { upvar 1 nonexist v; info exists v }
puts [c]
proc d {} { upvar 1 nonexist v; set v created }
d
puts $nonexist
proc e {} { global e_g; info exists e_g }
puts [e]
proc f {} { uplevel 1 [list set fvar "with space"] }
f
puts $fvar
proc g {args} { uplevel 1 $args }
g set gv 5
puts $gv
proc h {} { set l [info level]; uplevel 1 { set hl [info level] }; return $l }
puts [h] $hl
proc i {} { upvar #0 ::arr a; set a(1) one }
i
puts $arr(1)
proc j {} { global arr; array size arr }
puts [j]
proc k {} { variable kv 3; return $kv }
puts [k]
puts $kv
proc l2 {} { upvar 0 x y }
catch l2 m; puts $m
proc l3 {} { set x 1; upvar 0 x x }
catch l3 m; puts $m
