set a(b) 1
set {a} 2
catch {puts ${a}(b)} m; puts $m
set arr(x) X
puts $arr(x)(y)
set :: gl
catch {puts $::} m; puts "<$m>"
puts "[]"
puts [list {*}{} x]
puts x{*}y
puts "{*}y"
set l {1 2}
puts [list {*}$l{*}]
puts [list a {*}"" b]
set n 1; puts $n.$n
puts [set n]:[set n]
puts \{*\}
set x [list a\
b]
puts $x
puts "a\
    b"
set k "x y"
set h($k) 1
puts [array names h]
puts $h(x\ y)
set q(a,b) 2
set i a; set j b
puts $q($i,$j)
puts [expr {$q($i,$j) + 1}]
set e ""
puts "<$e>"
puts "a$"
puts a\$b
