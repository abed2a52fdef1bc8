puts [::tcl::mathfunc::abs -4]
puts [::tcl::mathfunc::max 1 9 3]
proc ::tcl::mathfunc::double2 {x} { expr {$x * 2} }
puts [expr {double2(21)}]
namespace eval ::tcl::mathfunc { proc triple {x} { expr {$x * 3} } }
puts [expr {triple(3) + 1}]
