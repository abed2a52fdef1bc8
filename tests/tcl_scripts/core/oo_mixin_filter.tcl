# mixins and filters, with the call chains tclsh builds
oo::class create Base { method m {} { return "Base" } ; method n {} { return n } }
oo::class create Log {
    method m {} { return "Log([next])" }
}
oo::class create Trace {
    method m {} { return "Trace([next])" }
}
oo::class create Obj { superclass Base; mixin Log; method m {} { return "Obj([next])" } }
Obj create o
puts [o m]
puts [info object call o m]
oo::objdefine o mixin Trace
puts [o m]
puts [info object mixins o]
puts [info class mixins Obj]
puts [info object call o m]
puts [info object isa mixin o Trace]
puts [info object isa typeof o Trace]
oo::objdefine o mixin -append Log
puts [info object mixins o]
puts [o m]
oo::objdefine o mixin -clear
puts [o m]
puts [catch {oo::define Log mixin Log} msg]:$msg
# filters
oo::class create Filt {
    variable calls
    method f args {
        lappend calls [self target]
        puts "filter [self filter] -> [self target] args=$args"
        set r [next {*}$args]
        return "<$r>"
    }
    method calls {} { return $calls }
    method plain {x} { return "plain $x" }
    filter f
}
Filt create fo
puts [fo plain 1]
puts [fo plain 2]
puts [info class filters Filt]
puts [info object call fo plain]
puts [fo calls]
oo::objdefine fo method own {} { return [my plain own] }
puts [fo own]
oo::define Filt filter -clear
puts [fo plain 3]
# object-level filter
oo::objdefine fo {
    method g {args} { return "g:[next {*}$args]" }
    filter g
}
puts [fo plain 4]
puts [info object filters fo]
puts [catch {fo calls} r]:$r
oo::objdefine fo filter -clear
puts [catch {self filter} r]:$r
oo::class create NoFilter { method m {} { self filter } }
puts [catch {[NoFilter new] m} r]:$r
# mixin with constructor and destructor
oo::class create MixCtor {
    constructor args { puts "MixCtor $args"; next {*}$args }
    destructor { puts "MixCtor dtor"; next }
}
oo::class create Target {
    constructor {a} { puts "Target $a" }
    destructor { puts "Target dtor" }
    mixin MixCtor
}
Target create t 1
t destroy
# unknown method handler
oo::class create U {
    method unknown {name args} { return "unknown $name ($args)" }
    method known {} { return known }
}
U create u
puts [u known]
puts [u whatever 1 2]
puts [info object call u whatever]
oo::class create C { method Priv {} {} ; method pub {} {} }; C create c
puts [info object call c Priv]
puts [info class call C Priv]
puts [info object call c pub]
oo::objdefine c method own {} {}
puts [info object call c own]
puts [catch {info object call c} r]:$r
puts [catch {info class call C} r]:$r
puts [catch {info class call c pub} r]:$r
