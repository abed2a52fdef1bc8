puts [set a [set b [set c 7]]]
puts "$a$b$c"
