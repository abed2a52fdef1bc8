oo::class create A
oo::class create B
oo::class create C { superclass A }
oo::define C superclass -append B
puts [info class superclasses C]
oo::define C superclass -clear
puts [info class superclasses C]
puts [catch {oo::define C superclass -clear x} r]:$r
oo::define C mixin A B
oo::define C mixin
puts [info class mixins C]:
oo::define C variable a b
oo::define C variable -set c
puts [info class variables C]
oo::define C variable
puts [info class variables C]
oo::define C variable -clear
puts [info class variables C]:
oo::define C filter -set x y
puts [info class filters C]
oo::define C filter x x z
puts [info class filters C]
puts [catch {::oo::define::superclass} r]:$r
puts [catch {oo::define C {superclass -append}} r]:$r
puts [info class superclasses C]
oo::class create Meta { superclass oo::class }
oo::define Meta superclass -clear
puts [info class superclasses Meta]
oo::define Meta superclass oo::class
Meta create X
puts [info class superclasses X]
puts [info object class X]
oo::define X superclass -clear
puts [info class superclasses X]
oo::class create Y { superclass }
puts [info class superclasses Y]
puts [catch {oo::define oo::class superclass A} r]:$r
oo::objdefine [A new] mixin A B
