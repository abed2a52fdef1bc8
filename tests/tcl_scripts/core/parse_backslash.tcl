puts "a\tb|"
puts "\x41\x4a\x4aZ"
puts "\u00e9\u0041"
puts "\101\60\7"
puts "a\\b"
puts "a\$b"
puts "\a\b\f\v" 
puts [string length "\a\b\f\v\r"]
puts "x\qy"
puts "\x"
puts "\u"
puts [string length "\U0001F600"]
