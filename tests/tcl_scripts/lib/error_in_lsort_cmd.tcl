proc cmp {a b} { expr {$a - $b} }
puts [lsort -command cmp {3 1 2}]
puts [lsort -command cmp {3 x 2}]
