oo::object create o; oo::objdefine o mixin oo::class; puts [catch {o new} r]:$r:$::errorCode; puts [catch {o create x} r]:$r; puts [catch {o createWithNamespace x y} r]:$r
oo::class create M {superclass oo::class}; oo::object create q; puts [catch {oo::objdefine q class M} r]:$r; puts [info object isa class q]; puts [catch {q new} r]:$r
oo::object create o2; oo::objdefine o2 mixin oo::class; puts [catch {o2 create} r]:$r; puts [catch {o2 create ""} r]:$r; oo::class create C; puts [catch {C create ""} r]:$r:$::errorCode
