proc p {l} { lindex $l bogus }
puts before
p {a b c}
puts after
