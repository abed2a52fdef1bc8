set a {a {b {c}} d}
puts $a
puts [llength $a]
puts {a\{b}
puts {\}}
set b {x
y}
puts $b
