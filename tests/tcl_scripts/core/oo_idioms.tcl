oo::class create S {
    variable items
    constructor {args} { set items $args }
    method cmp {a b} { expr {[string length $a] - [string length $b]} }
    method sorted {} { lsort -command {my cmp} $items }
    method tc {} { tailcall my sorted }
    method tc2 {} { tailcall my Priv 1 }
    method Priv {x} { return "priv $x [self]" }
    method map {} { lmap i $items { my Priv $i } }
}
S create s ccc a bb
puts [s sorted]
puts [s tc]
puts [s tc2]
puts [s map]
interp alias {} sortit {} s sorted
puts [sortit]
interp alias {} ss {} s
puts [catch {ss Priv 2} r]:$r
proc viaApply {} { apply {{o} { $o sorted }} s }
puts [viaApply]
oo::define S method dictish {} { set d [dict create a 1]; dict for {k v} $d { set r [my Priv $k] }; return $r }
puts [s dictish]
oo::define S method sw {x} { switch -- $x { a { return [my Priv a] } default { next } } }
puts [catch {s sw b} r]:$r
puts [s sw a]
oo::define S method try1 {} { try { my nosuch } on error {m} { return "caught: $m" } }
puts [s try1]
oo::define S method vw {} { my variable items; trace add variable items write [list apply {{args} { puts "write $args" }}]; lappend items d; return $items }
puts [s vw]
