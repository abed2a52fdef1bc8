set a hello
set b(x) world
set k x
puts [subst {$a ${a} $b(x) $b($k) [string length $a]}]
puts [subst {\$a \[x\]}]
puts [subst -nobackslashes {\n$a}]
