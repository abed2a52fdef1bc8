catch {error a b {E1 E2}}
puts $::errorCode
catch {expr {1/0}}
puts $::errorCode
catch {set nope}
puts $::errorCode
catch {nocmd}
puts $::errorCode
