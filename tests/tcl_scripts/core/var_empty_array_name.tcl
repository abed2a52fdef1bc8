# a variable name (i) is element i of the array named {} (Tcl parses name(index) with an empty name)
namespace eval n { proc p {} { variable {}; set (0) 0; set x(1) 1; return [list [array names {}] [info vars]] }; puts [p]; puts [array names {}] }
namespace eval m { proc p {} { variable {}; set {(0)} 0; return [array names {}] }; puts [p]; puts [array names {}] }
namespace eval k { proc p {} { variable a; set a(0) 0; return [array names a] }; puts [p]; puts [array names a] }
proc q {} { upvar #0 {} u; set u(3) 3 ; set (4) 4; array names {}}; puts [q]; puts [array names {}]
