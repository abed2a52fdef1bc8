oo::class create A { method m {x} { return A$x }; method z {} {my} }
oo::class create B { superclass A; method m {x} { next }; method n {} { next 1 2 } }
B create b
puts [catch {b m 1} r]:$r
puts [catch {b z} r]:$r
oo::define A method n {a} {}
puts [catch {b n} r]:$r
puts [catch {self} r]:$r
oo::define B method s {} { self bogus }
puts [catch {b s} r]:$r
oo::define B method s {} { self object extra }
puts [catch {b s} r]:$r
oo::define B method s {} { nextto }
puts [catch {b s} r]:$r
oo::define B method s {} { nextto nosuch }
puts [catch {b s} r]:$r
oo::define B method s {} { nextto b }
puts [catch {b s} r]:$r
oo::class create F { method f {} {} }
puts [catch {F create f; oo::objdefine f filter nosuch; f f} r]:$r
puts [catch {F create g; oo::objdefine g filter f; g f} r]:$r
oo::class create G { method unknown {} { return u } }
puts [catch {[G new] x} r]:$r
puts [catch {oo::objdefine b forward} r]:$r
oo::objdefine b forward fwd nosuchcmd a
puts [catch {b fwd} r]:$r:$::errorCode
puts [catch {b destroy extra} r]:$r
puts [catch {b varname} r]:$r
puts [catch {b eval} r]:$r
puts [catch {oo::copy b b} r]:$r
puts [catch {B createWithNamespace x ::oo} r]:$r
puts [catch {B createWithNamespace "" ::fresh} r]:$r
puts [catch {B create ::nosuchns::obj} r]:$r
oo::object create o; oo::objdefine o unexport destroy; puts [catch {o foo} r]:$r:$::errorCode
oo::class create C { method unknown args { next {*}$args } }
C create c
puts [catch {c zz} r]:$r:$::errorCode
puts [catch {c} r]:$r
oo::define C method unknown {} {}
puts [catch {c zz 1} r]:$r
