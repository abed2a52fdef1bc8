scan "1 2" "%d %d %d" a b
puts "$a $b"
scan abc %q
