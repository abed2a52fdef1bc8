# the definition slots are oo::Slot objects: -append -clear -set, the
# default operation of a bare list, their errors, Slot subclasses of one's own
oo::class create C
oo::define C variable -append x
oo::define C variable -append y z
puts [info class variables C]
oo::define C variable -set a
puts [info class variables C]
oo::define C variable -clear
puts [info class variables C]
oo::define C { variable foo; variable bar }
puts [info class variables C]
puts [info object class oo::define::variable]
puts [info object class ::oo::Slot]
puts [lsort [info class methods oo::Slot -all -private]]
puts [lsort [info class methods oo::Slot]]
puts [info object isa object oo::Slot]
puts [info class instances oo::Slot]
puts [lsort [info object methods ::oo::define::superclass -private]]
oo::class create D
oo::define D superclass -append C
puts [info class superclasses D]
oo::define D { mixin -append C; mixin -clear }
puts [info class mixins D]
set o [D new]
oo::objdefine $o { variable -append q r; variable s }
puts [info object variables $o]
oo::objdefine $o { filter -append f1; filter f2 }
puts [info object filters $o]
oo::objdefine $o mixin C
puts [info object mixins $o]
puts [catch {oo::define C variable -bogus x} m]; puts $m
puts [catch {oo::define C superclass -clear x} m]:$m
puts $::errorInfo
puts [catch {oo::define C {superclass -clear x}} m]:$m
puts [catch {oo::objdefine C variable -clear x} m]:$m
puts [catch {oo::define C self variable -clear x} m]:$m
puts [catch {oo::define C self {variable -clear x}} m]:$m
puts [catch {oo::define C {::oo::define::variable -clear x}} m]:$m
puts [catch {oo::define C self method x} m]:$m
puts [catch {oo::define C self mixin -clear x} m]:$m
puts [catch {oo::define C variable -set a b c} m]:$m
puts [info class variables C]
puts [catch {::oo::define::variable -set x} m]:$m
puts [catch {oo::define C variable a(b)} m]:$m
puts [catch {oo::define C variable -append a::b} m]:$m
puts [info class variables C]

# a slot class of one's own
oo::class create ListSlot {
    superclass oo::Slot
    variable items
    constructor {} { set items {} }
    method Get {} { return $items }
    method Set {list} { set items $list }
    method items {} { return $items }
}
ListSlot create ls
ls -append a b
ls -append c
puts [ls items]
ls d e
puts [ls items]
ls -set z
puts [ls items]
ls -clear
puts [llength [ls items]]
puts [catch {ls -bogus} m]:$m
puts [catch {::oo::Slot create foo} m]:$m
puts [catch {oo::define C {foo -append x}} m]:$m
puts [info class definition oo::Slot -append]
puts [info class definition oo::Slot unknown]
puts [info class forward oo::Slot --default-operation]
puts [info object forward oo::define::superclass --default-operation]
puts [info object methods oo::define::mixin -all]
