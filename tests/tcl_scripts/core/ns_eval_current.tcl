puts [namespace current]
namespace eval a { puts [namespace current] }
namespace eval a::b { puts [namespace current] }
namespace eval ::a { namespace eval c { puts [namespace current] } }
puts [namespace eval a { set x 5 }]
puts [namespace eval a {namespace current}]
catch {namespace eval} m; puts $m
