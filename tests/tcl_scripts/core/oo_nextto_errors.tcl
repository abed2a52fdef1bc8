oo::class create D
puts [catch {oo::objdefine D class D} r]:$r
oo::class create A { method m {} {} }
oo::class create B { superclass A; method m {} { nextto A }; destructor { nextto B }; constructor {} { nextto A } }
puts [catch {B new} r]:$r
oo::define B constructor {} {}
set b [B new]
puts [catch {$b destroy} r]:$r
oo::define oo::object renamemethod unknown unk
puts [catch {$b zz} r]:$r
oo::define oo::object renamemethod unk unknown
oo::define oo::object renamemethod unknown unk
set o [oo::object new]
puts [catch {$o zz} r]:$r:$::errorCode
oo::define oo::object renamemethod unk unknown
puts [catch {$o zz} r]:$r
oo::define oo::object renamemethod unknown unk
puts [catch {info class call oo::class n} r]:$r
puts [catch {info object call oo::class n} r]:$r
oo::define oo::object renamemethod unk unknown
puts [catch {info class call oo::class n} r]:$r
