namespace eval a { proc f {} {} ; namespace export f }
puts [namespace which a::f]
puts [namespace which set]
puts "<[namespace which nosuch]>"
namespace eval b { namespace import ::a::f }
puts [namespace origin b::f]
puts [namespace eval b {namespace which f}]
catch {namespace origin nosuch} m; puts $m
set gv 1
puts [namespace which -variable gv]
namespace eval a { variable av 2 }
puts [namespace which -variable a::av]
