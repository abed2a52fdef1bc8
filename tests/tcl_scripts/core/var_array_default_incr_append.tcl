incr c(x)
incr c(x) 5
append s(a) hello
append s(a) " world"
lappend l(1) a b
puts "$c(x) $s(a) $l(1)"
