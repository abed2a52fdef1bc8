oo::class create C { meth m {} { return m }; const {} { puts made } }
puts [[C new] m]
puts [catch {oo::define C { zork }} r]:$r
puts [catch {oo::define C { de }} r]:$r
puts [namespace eval ::oo::define {namespace unknown}]
oo::class create M { superclass oo::class }
puts [catch {M new r} r]:$r
