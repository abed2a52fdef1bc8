set pat b
switch b [list a {puts A} $pat {puts B}]
switch -- b a {puts A} $pat {puts B2}
proc sw {v} { switch -exact -- $v { 1 { set r one } 2 { set r two } default { set r many } }; return $r }
puts [sw 1][sw 2][sw 9]
