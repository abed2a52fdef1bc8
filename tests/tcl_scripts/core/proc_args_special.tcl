proc p {args} { return $args }
puts [p "a b" c]
puts [llength [p "a b" c]]
proc q {x} { return $x }
puts [q {a {b c}}]
