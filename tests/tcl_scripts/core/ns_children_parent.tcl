namespace eval p { namespace eval c1 {}; namespace eval c2 {} }
puts [lsort [namespace children p]]
puts [lsort [namespace children ::p c*]]
puts [namespace parent p::c1]
puts [namespace eval p { namespace parent }]
puts "<[namespace parent ::]>"
catch {namespace children nosuch} m; puts $m
