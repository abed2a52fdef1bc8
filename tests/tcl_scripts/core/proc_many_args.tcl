proc p {a b c d e f g} { return "$a$b$c$d$e$f$g" }
puts [p 1 2 3 4 5 6 7]
proc q {a b c d e f g h i j} { expr {$a+$b+$c+$d+$e+$f+$g+$h+$i+$j} }
puts [q 1 2 3 4 5 6 7 8 9 10]
