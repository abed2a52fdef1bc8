proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format
t format %d
t format %d x
t format %f abc
t format %d 1.5
t format %q 1
t format %
t format %5
t format {%1$s %s} a b
t format {%3$s} a
t format {%0$s} a
t format %c x
t format %llu -1
t format %f nan
t format %ll 1
t format %*d x 1
t format %.*d 1
t format %s a b
