set l {a b c}
puts [list {*}$l d]
puts [list {*}{x y} {*}[list 1 2]]
puts [llength [list {*}{}]]
puts [list {*}a]
puts {*}
puts [list {*}"p q"]
