# method frames: declared variables linked into each call, unset, upvar and
# global inside a method, recursion, traces, errors in bodies, next chains,
# mixins and filters added and removed between calls, destructors
oo::class create Counter {
    variable n log
    constructor {} { set n 0; set log {} }
    method add {k} { incr n $k }
    method get {} { return $n }
    method drop {} { unset n; return [info exists n] }
    method has {} { return [info exists n] }
    method again {} { set n 5 }
    method shadow {n} { return "param $n" }
    method viaUpvar {} { upvar 0 log n; set n hello; return $n }
    method withGlobal {} { global G; set G [incr n]; return $n }
    method recurse {d} {
        incr n
        if {$d > 0} { my recurse [expr {$d - 1}] }
        return $n
    }
    method err {} { incr n; error "bad $n" }
    method brk {} { break }
    method retcode {} { return -code error -errorcode {MY CODE} oops }
}
set c [Counter new]
for {set i 0} {$i < 10} {incr i} { $c add $i }
puts [$c get]
puts [$c drop]
puts [$c has]
puts [$c again]
puts [$c has]
puts [$c shadow 3]
puts [$c get]
puts [$c viaUpvar]
puts [$c get]
puts [lsort [info object vars $c]]
puts [$c withGlobal]
puts $G
puts [$c recurse 3]
puts [catch {$c err} msg]
puts $msg
puts $::errorInfo
puts [$c get]
puts [catch {$c brk} msg]
puts $msg
puts [catch {$c retcode} msg opts]
puts "$msg [dict get $opts -errorcode]"
puts [catch {$c add} msg]
puts $msg
puts [catch {$c add 1 2} msg]
puts $msg
puts [catch {$c add x} msg]
puts $msg

# a trace on a declared variable sees the method's writes
oo::class create Traced {
    variable v
    constructor {} {
        set v 0
        trace add variable v write [list apply {{args} { lappend ::seen [lindex $args 0] }}]
    }
    method bump {} { incr v }
}
set ::seen {}
Traced create t
t bump; t bump
puts $::seen

# inheritance and next with arguments, results and errors
oo::class create Base {
    variable depth
    constructor {args} { set depth [llength $args] }
    method describe {x} { return "base($x,$depth)" }
    method fail {} { error "from base" }
    destructor { puts "base dtor [self]" }
}
oo::class create Mid {
    superclass Base
    constructor {a b} { next $a $b extra }
    method describe {x} { return "mid<[next [string toupper $x]]>" }
    method fail {} { next }
    destructor { puts "mid dtor"; next }
}
oo::class create Leaf {
    superclass Mid
    method describe {x} { return "leaf{[next $x$x]}" }
}
Leaf create l 1 2
puts [l describe ab]
puts [catch {l fail} msg]
puts $msg
puts $::errorInfo
puts [info object class l]
puts [info class superclasses Leaf]
puts [info object call l describe]
l destroy

# mixins and filters on calls made through the fast path
oo::class create Logged {
    method add {k} { lappend ::calls "add $k"; next $k }
}
oo::class create Acc {
    variable total
    constructor {} { set total 0 }
    method add {k} { incr total $k }
}
set ::calls {}
Acc create a
a add 1
oo::objdefine a mixin Logged
a add 2
a add 3
oo::objdefine a mixin
a add 4
puts $::calls
puts [a add 0]
oo::class create Filt {
    variable total
    method watch {args} { lappend ::calls "filter [self target] $args"; next {*}$args }
    filter watch
}
set ::calls {}
Filt create f
oo::objdefine f { variable total; method add {k} { incr total $k } }
oo::objdefine f method init {} { set total 10 }
f init
puts [f add 5]
puts $::calls
oo::define Filt filter
puts [f add 5]
puts [llength $::calls]

# class variables redefined between calls
oo::class create Redef {
    variable a
    constructor {} { set a A; my variable b; set b B }
    method show {} { return [info exists a][info exists b] }
}
Redef create r
puts [r show]
oo::define Redef variable b
puts [r show]
oo::define Redef variable -append a
puts [r show]
puts [info class variables Redef]
puts [lsort [info object vars r]]

# destructors: order, errors, destroy inside a method
oo::class create D {
    destructor { puts "D dtor [namespace tail [self]]" }
    method suicide {} { my destroy; return done }
}
D create d1
D create d2
puts [d1 suicide]
puts [info object isa object d1]
D destroy
puts [info object isa object d2]
