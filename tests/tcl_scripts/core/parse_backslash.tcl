# Locale independent: tclsh writes stdout in the system encoding (iso8859-1 under LANG=C).
fconfigure stdout -encoding utf-8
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
