namespace eval a::b { proc c {} { return abc } }
puts [a::b::c]
puts [::a::b::c]
namespace eval a { puts [b::c] }
