oo::class create Base {
    method work {x} { return "work($x)" }
    method Logf args { return "L<[next {*}$args]>" }
}
oo::class create FM {
    method Mf args { return "M<[next {*}$args]>" }
    filter Mf
}
oo::class create Sub {
    superclass Base
    mixin FM
    filter Logf
    method Sf args { return "S<[next {*}$args]>" }
}
Sub create s
puts [s work 1]
puts [info object call s work]
puts [info class call Sub work]
oo::objdefine s { method Of args { return "O<[next {*}$args]>" }; filter Of }
puts [s work 2]
puts [info object call s work]
oo::define Sub filter -append Sf
puts [s work 3]
puts [info object call s work]
# inside a filter, calls on the same object bypass filters
oo::class create Reent {
    method f args {
        if {[self target] eq "::Reent inner"} { return "direct inner" }
        return "f([my inner])+[next {*}$args]"
    }
    method inner {} { return inner }
    method outer {} { return outer }
    filter f
}
Reent create r
puts [r outer]
puts [r inner]
# filter methods see the called method's arguments
oo::class create Args {
    method f {args} { return "[self target] $args -> [next {*}$args]" }
    method m {a b} { return [expr {$a + $b}] }
    filter f
}
puts [[Args new] m 2 3]
# a filter on unknown methods
oo::class create UF {
    method f args { return "f:[next {*}$args]" }
    method unknown {name args} { return "unknown $name" }
    filter f
}
puts [[UF new] zzz]
puts [info object call [UF new] zzz]
