proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

puts hello
puts "two words"
puts -nonewline "no newline"
puts ""
puts stdout "to stdout"
puts -nonewline stdout "x"
puts stdout ""
puts stderr "to stderr"
t puts
t puts a b c
t puts -nonewline a b c
t puts nochan x
t puts stdin x
t puts a b c d
flush stdout
puts "after flush"
