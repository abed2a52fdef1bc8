set x {a;b}
puts $x
puts "a;b"
puts [llength {a;b c}]
