set a A
set b {$a}
puts [subst $b]
puts [subst {[subst {$a}]}]
puts [subst {x\ny}]
set arr(k) val
puts [subst {$arr(k) ${a}}]
