proc d {a {b 2} {c 3}} { list $a $b $c }
puts [d 1]
puts [d 1 5]
puts [d 1 5 6]
proc v {a args} { list $a $args }
puts [v 1]
puts [v 1 2 3]
proc o {args} { llength $args }
puts [o] [o a b {c d}]
proc m {a {b x} args} { list $a $b $args }
puts [m 1]
puts [m 1 2 3 4]
