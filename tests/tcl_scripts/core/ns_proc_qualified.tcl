namespace eval x {}
proc x::f {} { return [namespace current] }
puts [x::f]
proc ::x::g {} { return g }
puts [::x::g]
catch {proc nosuchns::h {} {}} m; puts $m
puts [lsort [info commands x::*]]
