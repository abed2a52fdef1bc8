# dict lappend grows a list only its dict holds in place; a list shared with
# another variable, another dict, the dict's old value or an element read out
# must keep its value (as Tcl copies a shared list)
proc show {args} { foreach n $args { upvar 1 $n v; puts "$n = <$v>" } }
set d {}
dict lappend d k 1
dict lappend d k 2 3
set e $d
dict lappend d k 4
set x [dict get $d k]
dict lappend d k 5
show d e x
set l [list p q]
dict set f k $l
dict lappend f k r
show f l
set g [dict create k [list a b]]
set h $g
dict lappend g k c
dict lappend h k d
show g h
proc p {} {
    set d [dict create a {x y}]
    for {set i 0} {$i < 5} {incr i} { dict lappend d a $i; set s$i [dict get $d a] }
    puts "$d | $s0 | $s2 | $s4"
    dict lappend d b
    dict lappend d c {} {}
    puts $d
    set d [dict create a "\{"]
    catch {dict lappend d a x} m
    puts "$m | $d"
    set q "a b c"
    catch {dict lappend q a x} m
    puts "$m | $q"
    dict lappend n z 1
    puts $n
}
p
set arr(x) {k {1 2}}
dict lappend arr(x) k 3
set y [dict get $arr(x) k]
dict lappend arr(x) k 4
puts "$arr(x) | $y"
