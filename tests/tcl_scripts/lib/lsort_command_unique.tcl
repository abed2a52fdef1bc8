proc c {a b} { puts "cmp $a $b"; string compare [string tolower $a] [string tolower $b] }
puts [lsort -command c -unique {b A a B c a}]
puts [lsort -command c -unique -decreasing {b A a B c a}]
puts [lsort -command c {d c b a e}]
