puts [llength "a b c"]
puts [llength {a {b c} "d e" f\ g}]
puts [lindex {a {b c} "d e" f\ g} 2]
puts [lindex {a {b c} "d e" f\ g} 3]
puts [llength "  a   b  "]
puts [llength "a\nb\tc"]
catch {llength "a {b"} m; puts $m
catch {llength "a \"b"} m; puts $m
catch {llength "{a}b"} m; puts $m
catch {llength "\"a\"b"} m; puts $m
puts [lindex {"a\tb" x} 0]
puts [llength {}]
puts [lindex "{a b} c" 0]
