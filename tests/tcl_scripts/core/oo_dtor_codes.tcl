oo::class create C { destructor {return -code break} }
C create o
puts [list [catch {o destroy} r] $r]
puts [info commands o]
oo::class create K { destructor { return -code continue } }
foreach i {1 2} { K create k$i; k$i destroy; puts "not reached $i" }
puts [info commands k*]
oo::define oo::class destructor {my m}
oo::class create D
puts [list [catch {D destroy} r] $r]
oo::class create M { superclass oo::class }
puts [list [catch {M new r} r] $r]
oo::define oo::class destructor {}
