# variables in methods, object namespaces, self, my
oo::class create V {
    variable x y
    constructor {} { set x 1; set y(a) 2 }
    method show {} { return "$x $y(a)" }
    method viaMy {} { my variable z; incr z; return $z }
    method viaVariable {} { variable w; lappend w [llength $w]; return $w }
    method names {} { return [lsort [info vars]] }
    method locals {} { set loc 1; return [lsort [info locals]] }
    method ns {} { return [list [namespace current] [self namespace]] }
    method param {x} { return "param $x" }
    method vn {} { return [my varname x] }
    method lev {} { return [info level 0] }
    method who {} { return [list [self] [self object] [self class] [self method]] }
    method caller {} { return [[self] callee] }
    method callee {} { return [self caller] }
}
V create v
puts [v show]
puts [v viaMy]
puts [v viaMy]
puts [v viaVariable]
puts [v viaVariable]
puts [v names]
puts [v locals]
puts [expr {[lindex [v ns] 0] eq [info object namespace v]}]
puts [expr {[lindex [v ns] 1] eq [info object namespace v]}]
puts [v param 7]
puts [v show]
puts [expr {[v vn] eq "[info object namespace v]::x"}]
puts [set [v vn]]
puts [v lev]
puts [v who]
puts [v caller]
puts [lsort [info object vars v]]
puts [info object vars v z]
puts [lsort [info object variables v]]
puts [info class variables V]
namespace eval [info object namespace v] { set x 42 }
puts [v show]
puts [namespace eval [info object namespace v] { namespace path }]
puts [lsort [info commands [info object namespace v]::*]]
puts [v eval { set x }]
puts [v eval { list [self] [namespace current] }]
puts [expr {[v eval namespace current] eq [info object namespace v]}]
puts [catch {v eval} r]:$r
puts [catch {v eval {error oops}} r]:$r
puts $::errorInfo
puts [catch {my foo} r]:$r
puts [catch {self} r]:$r
puts [catch {::oo::Helpers::self} r]:$r
puts [catch {::oo::Helpers::next} r]:$r
puts [catch {[info object namespace v]::my show} r]:$r
puts [catch {[info object namespace v]::my} r]:$r
puts [catch {v varname} r]:$r
oo::class create S { method m {} { self foo } }
puts [catch {[S new] m} r]:$r
# object variables declared on the object
oo::objdefine v { variable q; method setq {v} { set q $v } }
v setq 5
puts [v eval { set q }]
puts [info object variables v]
# rename an object's command
rename v vv
puts [vv who]
puts [info object isa object v]:[info object isa object vv]
# uplevel and upvar from a method
proc helper {} { uplevel 1 { set x } }
oo::define V method up {} { helper }
puts [vv up]
proc setter {name} { upvar 1 $name n; set n fromproc }
oo::define V method up2 {} { setter x; return $x }
puts [vv up2]
# self caller from a plain proc called by a method: not an object
proc notobj {} { vv callee }
puts [catch {notobj} r]:$r
oo::class create A {
  method callee {} { self caller }
  method viaNs {} { namespace eval ::elsewhere { a callee } }
  method viaUplevel {} { uplevel 1 { a callee } }
  method direct {} { a callee }
}
A create a
puts [a direct]
puts [catch {a viaNs} r]:$r
proc p {} { a viaUplevel }
puts [catch {p} r]:$r
oo::define A method up2 {} { a viaUplevel }
puts [catch {a up2} r]:$r
