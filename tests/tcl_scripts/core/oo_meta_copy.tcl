# metaclasses and oo::copy
oo::class create Meta {
    superclass oo::class
    constructor {args} {
        puts "Meta ctor [self]"
        next {*}$args
    }
    method instanceCount {} { return [llength [info class instances [self]]] }
}
Meta create Thing {
    method hello {} { return "hello from [self]" }
}
Thing create t1
Thing create t2
puts [t1 hello]
puts [Thing instanceCount]
puts [info object class Thing]
puts [info object isa metaclass Meta]:[info object isa metaclass Thing]:[info object isa class Thing]
puts [info class superclasses Meta]
puts [lsort [info class instances Meta]]
puts [lsort [info class methods Meta -all]]
set anon [Meta new { method x {} { return x } }]
puts [[$anon new] x]
puts [catch {Meta create Bad2 {error broken}} r]:$r
puts [info commands Bad2]
# a class made by oo::class new
puts [catch {oo::class new} r]:$r
set k [oo::class create Kls]
oo::define $k method m {} { return m }
puts [[$k new] m]
# oo::copy
oo::class create Pt {
    variable x y
    constructor {a b} { set x $a; set y $b }
    method get {} { return "$x,$y" }
    method move {dx} { incr x $dx }
}
Pt create p 1 2
oo::objdefine p method extra {} { return extra }
p move 5
oo::copy p q
puts [q get]
q move 1
puts [q get]:[p get]
puts [q extra]
puts [info object class q]
oo::copy p
puts [catch {oo::copy} r]:$r
puts [catch {oo::copy nosuch} r]:$r
puts [catch {oo::copy p q} r]:$r
oo::copy Pt Pt2
Pt2 create p2 7 8
puts [p2 get]
puts [info class instances Pt2]
oo::class create Cl {
    variable arr
    method fill {} { set arr(a) 1; set arr(b) 2 }
    method dump {} { return [lsort [array names arr]] }
    method <cloned> {from} { puts "cloned from $from"; next $from }
}
Cl create c1
c1 fill
oo::copy c1 c2
puts [c2 dump]
oo::class create A { method m {} { return A } }
oo::class create B { superclass A; method m {} { return B[next] } }
oo::copy B B2
puts [[B2 new] m]
puts [info class subclasses A]:[info class subclasses oo::object]
puts [info object class B2]:[info class superclasses B2]
B destroy
puts [[B2 new] m]
oo::class create A { method <cloned> {x} { my destroy } }
A create a
puts [list [catch {oo::copy a} r] $r]
oo::define A method <cloned> {x} { error "no copies" }
puts [list [catch {oo::copy a b} r] $r]
puts [info commands b]:[info class instances A]
