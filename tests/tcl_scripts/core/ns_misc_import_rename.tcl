namespace eval a { namespace eval b {} ; proc b::c {} { return [namespace current] } }
puts [a::b::c]
catch {namespace eval a { proc zz::c {} {} }} m; puts $m
namespace eval x { variable v 1 }
proc x::get {} { variable v; return $v }
puts [x::get]
puts [namespace eval x { namespace which -variable v }]
namespace eval x { namespace export get }
namespace eval y { namespace import ::x::get; puts [get] }
puts [namespace origin y::get]
rename x::get x::got
catch {y::get} m; puts $m
puts [info commands y::*]
namespace eval ::q {}
puts [namespace children :: q*]
puts [namespace qualifiers ::a::b::]
puts [namespace tail ::a::b::]
