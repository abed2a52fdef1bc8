namespace eval ns { variable v 10 }
puts $ns::v
puts $::ns::v
set ns::w 3
puts $ns::w
