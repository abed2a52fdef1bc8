puts [lsort -integer {3 1 2}]
lsort -integer {3 one 2}
