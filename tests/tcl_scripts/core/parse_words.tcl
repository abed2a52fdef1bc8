set a hello
puts $a
puts "two words"
puts {braced $a [b]}
puts a\ b
set x 1;set y 2; puts "$x$y"
puts [list a b c]
