proc failing {args} { error "failed with $args" }
oo::class create A {
    forward fw failing x
    method m {} { error "in A" }
    method lev {} { info level 0 }
    method lev2 {args} { list [info level] [info level 0] }
}
oo::class create B { superclass A; method m {} { next }; method lev {} { next } }
B create b
catch {b fw 1}
puts $::errorInfo
catch {b m}
puts $::errorInfo
puts [b lev]
puts [b lev2 1 2]
proc p {} { b lev2 }
puts [p]
oo::define B method um {} { my nosuch }
catch {b um}
puts $::errorInfo
oo::define B method ex {} { expr {1/0} }
catch {b ex}
puts $::errorInfo:$::errorCode
oo::objdefine b method om {} { b m }
catch {b om}
puts $::errorInfo
set r [catch {oo::class create Q {method m {} {} ; bogus}} msg]
puts $r:$msg
puts $::errorInfo
oo::define B constructor {x} { puts "B ctor $x" }
catch {B new}
puts $::errorInfo
catch {B create bb}
puts $::errorInfo
