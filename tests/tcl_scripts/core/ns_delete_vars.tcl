namespace eval v { variable x 1 }
namespace delete v
puts [info exists v::x]
namespace eval v {}
puts [info exists v::x]
