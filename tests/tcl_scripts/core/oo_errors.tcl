# error messages and ::errorInfo traces of methods
oo::class create E {
    method fail {} { error "method failed" }
    method deeper {} { my fail }
    method args2 {a b} {}
    method opt {a {b 1} args} {}
    constructor {} {}
}
E create e
foreach script {
    {e fail}
    {e deeper}
    {e args2}
    {e args2 1 2 3}
    {e opt}
    {e}
    {e nosuch}
    {E}
    {E nosuch}
    {oo::class}
    {oo::object}
    {oo::object create}
    {E new extra}
    {next}
    {self}
    {info object}
    {info object class}
    {info object class nosuch}
    {info object foo e}
    {info class foo E}
    {info class superclasses e}
    {info class instances nosuch}
    {info object methods}
    {info object methods e -bogus}
    {info object isa}
    {info object isa bogus e}
    {info object isa typeof e}
    {info object isa typeof e nosuch}
    {info object definition e fail}
    {info class definition E nosuch}
    {info class definition E fail extra}
    {info class forward E fail}
    {info object namespace nosuch}
    {info object call e}
} {
    set code [catch $script msg]
    puts "$script -> $code: $msg"
    puts "  code: $::errorCode"
}
catch {e deeper}
puts $::errorInfo
catch {E create e2; e2 args2 1}
puts $::errorInfo
oo::objdefine e method own {} { error "own failed" }
catch {e own}
puts $::errorInfo
oo::define E constructor {} { error "ctor failed" }
catch {E new}
puts $::errorInfo
oo::define E destructor { error "dtor failed" }
oo::define E constructor {} {}
E create e3
catch {e3 destroy}
puts $::errorInfo
proc outer {} { e fail }
catch {outer}
puts $::errorInfo
oo::class create Brk { method b {} { break } method c {} { continue } }
Brk create brk
puts [catch {brk b} r]:$r
puts [catch {brk c} r]:$r
foreach i {1 2 3} { if {$i == 2} { brk b }; puts $i }
