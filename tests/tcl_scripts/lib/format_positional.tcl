proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format {%1$s-%2$s-%1$s} a b
t format {%2$d %1$x} 255 10
t format {%1$*2$d|} 5 8
t format {%3$s %1$s %2$s} a b c
t format {%1$5.2f|%1$-8.1f|} 3.14159
t format {%1$s %2$s} only
t format {%1$s %%} x
t format {%1$c%2$c} 72 105
