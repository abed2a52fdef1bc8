# assorted TclOO patterns
oo::class create Base {
    method Hidden {} { return "hidden [self class]" }
    method pub {} { return pub }
}
oo::class create Sub { superclass Base; export Hidden; unexport pub }
Sub create s
puts [s Hidden]
puts [catch {s pub} r]:$r
puts [lsort [info class methods Sub -private]]
puts [lsort [info class methods Sub -all]]
puts [lsort [info object methods s -all]]
# self call
oo::class create SC {
    method m {} { return [self call] }
    method f args { next {*}$args }
}
SC create sc
puts [sc m]
oo::objdefine sc filter f
puts [sc m]
puts [info object call sc m]
oo::objdefine sc filter -clear
# tailcall and uplevel in methods
oo::class create TC {
    method t {} { tailcall string toupper abc }
    method u {} { uplevel 1 {set fromMethod 1} }
    method ret {} { return -code error -errorcode {MY CODE} "custom" }
}
TC create tc
puts [tc t]
tc u
puts $fromMethod
puts [catch {tc ret} r]:$r:$::errorCode
# methods with odd names
oo::define TC method {two words} {} { return tw }
puts [tc {two words}]
oo::define TC method ns::x {} { return nsx }
puts [tc ns::x]
# objects creating objects: relative names go to the creator's namespace
oo::class create Maker { method make {} { oo::object create child; return [info commands child] } }
Maker create mk
puts [string match ::oo::Obj*::child [lindex [mk make] 0]]
puts [string match *child [mk eval {namespace which child}]]
# namespace which and namespace current in methods
oo::define Maker method where {} { namespace which my }
puts [expr {[mk where] eq "[info object namespace mk]::my"}]
# class-level variable used by a subclass method: not declared there
oo::class create VB { variable v; constructor {} { set v base } method getv {} { return $v } }
oo::class create VS { superclass VB; method raw {} { info exists v } method viaMy {} { my variable v; return $v } }
VS create vs
puts [vs getv]:[vs raw]:[vs viaMy]
# array variables through my variable and varname
oo::define VS method arr {} { my variable a; set a(k) 1; array names a }
puts [vs arr]
puts [string match *::a(k) [vs varname a(k)]]
# forward to an object's own method and to a command in its namespace
oo::class create Fw {
    constructor {} { proc [namespace current]::helper {x} { return "helped $x" } }
    forward help helper
    forward self2 my selfname
    method selfname {} { return [self] }
}
Fw create fw
puts [fw help 1]
puts [fw self2]
# info object definition / forward of object methods
oo::objdefine fw { method om {a {b 2}} { return $a$b } ; forward of lappend x }
puts [info object definition fw om]
puts [info object forward fw of]
puts [info object methodtype fw om]:[info object methodtype fw of]
# a method calling next with changed arguments
oo::class create N1 { method m {args} { return "N1:$args" } }
oo::class create N2 { superclass N1; method m {args} { next {*}[lreverse $args] } }
puts [[N2 new] m a b c]
# class in a namespace
namespace eval geo {
    oo::class create Shape { method area {} { return 0 } }
    oo::class create Sq { superclass Shape; constructor {s} { variable side $s } method area {} { variable side; expr {$side*$side} } }
}
puts [[geo::Sq new 4] area]
puts [info class superclasses geo::Sq]
puts [catch {oo::class create ::nosuchns::X} r]:$r
# destroy during iteration of instances
oo::class create Many
for {set i 0} {$i < 5} {incr i} { Many create m$i }
foreach o [info class instances Many] { $o destroy }
puts [llength [info class instances Many]]
# info class methods order (Tcl's hash order) with many methods
oo::class create Lots
foreach n {alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi omicron pi rho sigma tau} {
    oo::define Lots method $n {} {}
}
puts [info class methods Lots]
oo::define Lots deletemethod gamma pi
puts [info class methods Lots]
