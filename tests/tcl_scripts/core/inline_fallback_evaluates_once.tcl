# An inlined append/lappend whose variable is not in its fast-path form
# (not a string, not an unshared list) gives the command the value it has
# already computed: the value word runs once.
proc p {} {
    set i 0
    set x 5
    incr x
    append x [incr i]
    lappend y [incr i]
    set z [list a b]
    set w $z
    lappend z [incr i]
    append u [incr i]
    puts "$x $y $z $u $i"
}
p
set i 0
set n 5
incr n
append n [incr i]
lappend m [incr i]
puts "$n $m $i"
