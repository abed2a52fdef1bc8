# creation and destruction
oo::class create L {
    constructor {name} { variable n $name; puts "ctor $name" }
    destructor { variable n; puts "dtor $n" }
}
L create a A
L create b B
L create c C
rename a ""
namespace delete [info object namespace b]
puts [info commands b]
c destroy
puts [info class instances L]
# a failing constructor destroys the half-made object
oo::class create Bad {
    constructor {} { puts "in ctor"; error "ctor failed" }
    destructor { puts "Bad dtor" }
}
puts [catch {Bad create bad} r]:$r
puts [info commands bad]
puts $::errorInfo
# a failing destructor: the object still goes
oo::class create BadD { destructor { error "dtor failed" } }
BadD create bd
puts [catch {bd destroy} r]:$r
puts [info commands bd]
# destroying a class destroys its instances and subclasses
oo::class create P { destructor { puts "P dtor [self]" } }
oo::class create Q { superclass P }
P create p1
Q create q1
P destroy
puts [info commands p1]:[info commands q1]:[info commands Q]
# destroy inside a method
oo::class create Self { method kill {} { my destroy; return after } }
Self create s
puts [s kill]
puts [info commands s]
# createWithNamespace
oo::class create W { method ns {} { namespace current } }
W createWithNamespace w ::myns
puts [w ns]
puts [namespace exists ::myns]
w destroy
puts [namespace exists ::myns]
puts [catch {W createWithNamespace} r]:$r
# objects named in namespaces and relative names
namespace eval space { oo::class create K { method hi {} { return hi } } }
space::K create space::k
puts [space::k hi]
namespace eval space { puts [k hi]; puts [K create k2] }
puts [info class instances space::K]
puts [catch {L new} r]:$r
puts [catch {L create x 1 2} r]:$r
puts [catch {L create "" 1} r]:$r
# new objects of oo::object
set o [oo::object new]
puts [info object class $o]
puts [lsort [info object methods $o -all]]
puts [catch {$o foo} r]:$r
oo::object create plain
puts [plain destroy]
puts [catch {plain} r]:$r
