# rename makes the namespaces of its target, as TclRenameCommand (basic-18.4, 18.5)
proc p {} {return hi}
rename p :::george::martha
puts [george::martha]
puts [namespace exists george]
proc q {} {return q}
rename q ::a::b::c
puts [list [namespace exists ::a::b] [::a::b::c] [info commands ::a::b::*]]
proc q2 {} {}
puts [list [catch {rename q2 :::george::martha} m] $m [info commands q2]]
proc q3 {} {return q3}
namespace eval n { rename ::q3 inner::q3 }
puts [list [namespace exists n::inner] [n::inner::q3]]
proc q4 {} {}
puts [list [catch {rename q4 ::x::} m] $m [namespace exists x] [info commands ::x::*]]
puts [list [catch {rename nosuch ::y::z} m] $m [namespace exists y]]
