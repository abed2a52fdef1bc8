# inheritance, next, method resolution order
oo::class create Animal {
    constructor {name} {
        variable n $name
        puts "Animal ctor $name"
    }
    method speak {} { return "..." }
    method describe {} {
        variable n
        return "$n says [my speak]"
    }
    destructor { puts "Animal dtor" }
}
oo::class create Dog {
    superclass Animal
    constructor {name} {
        puts "Dog ctor"
        next $name
    }
    method speak {} { return "Woof ([next])" }
    destructor { puts "Dog dtor"; next }
}
oo::class create Puppy {
    superclass Dog
    method speak {} { return "Yip [next]" }
}
Puppy create p rex
puts [p describe]
puts [info class superclasses Puppy]
puts [info class subclasses Animal]
puts [info object class p Animal]
puts [info object class p Puppy]
puts [info object isa typeof p Dog]
puts [info object call p speak]
puts [info class call Dog speak]
p destroy
# diamond
oo::class create A { method m {} { return "A" } }
oo::class create B { superclass A; method m {} { return "B[next]" } }
oo::class create C { superclass A; method m {} { return "C[next]" } }
oo::class create D { superclass B C; method m {} { return "D[next]" } }
D create d
puts [d m]
puts [info object call d m]
# next beyond the end
oo::class create E { method m {} { next } }
E create e
puts [catch {e m} msg]:$msg:$::errorCode
oo::class create F { constructor {} { next } }
puts [catch {F new} msg]:$msg
# self next / nextto
oo::class create G { superclass B; method m {} { puts [self next]; return "G[nextto A]" } }
G create g
puts [g m]
puts [catch {oo::define G method q {} {nextto D}; g q} msg]:$msg
puts [catch {oo::define G method q {} {nextto G}; g q} msg]:$msg
# changing superclass later
oo::define E superclass B
puts [info object call e m]
puts [e m]
puts [catch {oo::define A superclass D} msg]:$msg
puts [catch {oo::define D superclass B B} msg]:$msg
puts [catch {oo::define D superclass nosuch} msg]:$msg
