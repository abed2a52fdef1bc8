# info exists of array elements: a local array, a global one, an upvar'd
# array, an element linked by upvar, env, odd names (empty index, nested
# parens, a name with no open paren), a scalar read as an array
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
array set g {a 1 {} 2 (x) 3 b(c) 4}
foreach n {g(a) g() g((x)) g(b(c)) g(z) g g(a g) (a) ) () g(a)) ::g(a) ::g(z)} { t info exists $n }
proc p {} {
    array set a {1 x}
    set s 5
    upvar #0 g gg
    upvar #0 g(a) ga
    foreach n {a(1) a(2) s(1) gg(a) gg(z) ga ga(1) g(a) ::g(a) env(PATH) env(NO_SUCH_VAR_X)} { t info exists $n }
    unset a(1)
    t info exists a(1)
    t info exists a
    unset a
    t info exists a(1)
    t info exists
    t info exists a b
}
p
set l [list g(a)]
t info exists $l
namespace eval ns { variable v; array set v {k 1} }
t info exists ns::v(k)
t info exists ::ns::v(j)
namespace eval ns { t info exists v(k) }
