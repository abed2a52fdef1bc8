oo::class create D { destructor { puts "D dtor: [catch {next} r]:$r" } }
D create d
d destroy
oo::class create E { destructor { puts [self next]; puts [self method]; puts [self call] } }
E create e
e destroy
oo::class create F { constructor {} { puts [self call]; puts [self method]; puts [self next] } }
F new
oo::class create G { superclass F; constructor {} { puts [self next]; next } }
G new
puts [info class call G <constructor>]
oo::class create X { destructor { error boom } }
X create x
rename x ""
puts "after rename"
X create y
namespace delete [info object namespace y]
puts "after ns delete"
X create z
puts [catch {z destroy} r]:$r
X create w
X destroy
puts "after class destroy"
oo::class create C { destructor { set x 5 } }; puts [[C new] destroy]
oo::class create D { superclass C; destructor { next; return 7 } }; puts [[D new] destroy]
set o [C new]; puts [rename $o ""]
