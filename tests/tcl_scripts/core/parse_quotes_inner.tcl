set a "a {b} c"
puts $a
set b "[list x y] z"
puts $b
puts "a\"b"
puts "{"
