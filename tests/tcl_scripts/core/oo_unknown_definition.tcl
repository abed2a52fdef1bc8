oo::class create C
puts [catch {::oo::UnknownDefinition} r]:$r:$::errorCode
puts [catch {::oo::UnknownDefinition meth} r]:$r:$::errorCode
oo::define C { ::oo::UnknownDefinition meth m {} { return m } }
puts [[C new] m]
puts [catch {oo::define C { ::oo::UnknownDefinition zz }} r]:$r:$::errorCode
puts [catch {oo::define C { ::oo::UnknownDefinition e x }} r]:$r:$::errorCode
puts [lsort [info commands ::oo::*]]
