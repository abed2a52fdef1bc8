set vars {a b}
set body {puts "$a-$b"}
foreach $vars {1 2 3 4} $body
set l {x y}
foreach [list v] $l { puts $v }
