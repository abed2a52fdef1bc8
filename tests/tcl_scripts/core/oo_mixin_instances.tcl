oo::class create X { destructor { puts "X dtor [self]" }; method hi {} { return hi } }
oo::class create Y
X create x1
oo::object create y; oo::objdefine y mixin X
Y create y2; oo::objdefine y2 mixin X Y
puts [info class instances X]:[info class instances Y]
oo::objdefine y mixin -clear
puts [info class instances X]
oo::objdefine y mixin X
puts [y hi]
x1 destroy
puts [info class instances X]
oo::copy y y3
puts [info class instances X]
X destroy
puts [lsort [info commands y*]]:[info commands x*]
puts [catch {info object mixins y2} r]:$r
