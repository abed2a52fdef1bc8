oo::class create C { export eval varname; unexport destroy; method Foo {} {return foo} }
C create c
puts [catch {c eval {self}} r]:$r
puts $::errorInfo
puts [c eval {namespace tail [namespace current]}]
puts [catch {c destroy} r]:$r
puts [info class methods C]
puts [info class methods C -private]
puts [info class methods C -all]
puts [info class methods C -all -private]
puts [info object methods c -all]
oo::objdefine c export Foo destroy
puts [info object methods c]
puts [info object methods c -private]
puts [c Foo]
puts [info object methods c -all]
oo::class create D { superclass C }
D create d
puts [info object methods d -all]
puts [catch {d destroy} r]:$r
oo::define D export destroy
d destroy
puts [info commands d]
oo::objdefine c unexport eval
puts [catch {c eval {self}} r]:$r
oo::class create M { method Foo {} { return "M[next]" } }
oo::objdefine c mixin M
puts [c Foo]
puts [info object call c Foo]
c destroy
