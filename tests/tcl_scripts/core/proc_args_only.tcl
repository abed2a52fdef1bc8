proc p args { return [llength $args]:$args }
puts [p]
puts [p a]
puts [p a b]
proc q {{x {}}} { return "<$x>" }
puts [q]
