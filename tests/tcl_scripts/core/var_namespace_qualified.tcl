set ::top 1
namespace eval a::b { set ::a::b::deep 2 }
puts $::a::b::deep
puts [set a::b::deep]
catch {set ::nons::x 1} m; puts $m
proc p {} { set ::fromproc 3 }
p
puts $fromproc
