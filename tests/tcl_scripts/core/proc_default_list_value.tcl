proc p {{opts {a 1 b 2}}} { return [llength $opts] }
puts [p]
puts [p {x}]
puts [info default p opts d] $d
