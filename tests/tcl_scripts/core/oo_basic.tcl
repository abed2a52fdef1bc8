# TclOO basics: classes, objects, methods, constructors, destructors
oo::class create Counter {
    variable count
    constructor {{start 0}} {
        set count $start
    }
    method incr {{by 1}} {
        incr count $by
    }
    method get {} {
        return $count
    }
    method Hidden {} {
        return hidden
    }
    method callHidden {} {
        my Hidden
    }
    destructor {
        puts "destroying [self] at $count"
    }
}
Counter create c1
c1 incr
c1 incr 5
puts [c1 get]
set c2 [Counter new 10]
puts [string match ::oo::Obj* $c2]
$c2 incr
puts [$c2 get]
puts [c1 callHidden]
puts [catch {c1 Hidden} msg]:$msg
puts [catch {c1 nosuch} msg]:$msg:$::errorCode
puts [catch {c1} msg]:$msg
puts [catch {c1 incr 1 2} msg]:$msg
puts [catch {Counter create c1} msg]:$msg:$::errorCode
puts [catch {Counter create} msg]:$msg
puts [info object class c1]
puts [lsort [info class instances Counter]]
c1 destroy
puts [info commands c1]
rename $c2 ""
puts [info class instances Counter]
# objects in namespaces
namespace eval ns {
    Counter create inner 3
}
puts [ns::inner get]
puts [info object isa object ::ns::inner]
namespace delete ns
puts [info object isa object ::ns::inner]
# method result and return codes
oo::class create R {
    method r1 {} { return -code break }
    method r2 {} { return -level 2 deep }
    method r3 {} { return [list a b] }
    method r4 {args} { return $args }
}
R create r
puts [catch {r r1} m]:$m
proc p {} { r r2; return shallow }
puts [p]
puts [r r3]
puts [r r4 x {y z}]
puts [r r4]
for {set i 0} {$i < 3} {incr i} { if {$i == 1} { r r1 } ; puts i=$i }
