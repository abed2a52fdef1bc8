namespace eval a { namespace export x; proc x {} { return ax } }
namespace eval b { namespace export x; proc x {} { return bx } }
namespace import a::x
catch {namespace import b::x} m; puts $m
namespace import -force b::x
puts [x]
