namespace eval m set x 5
puts $m::x
namespace eval m {set y} 6
puts $m::y
