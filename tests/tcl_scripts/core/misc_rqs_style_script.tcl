proc measure {n} {
    set sum 0.0
    for {set i 1} {$i <= $n} {incr i} {
        set sum [expr {$sum + 1.0/($i*$i)}]
    }
    return $sum
}
foreach n {10 100 1000} {
    set v [measure $n]
    puts [format "%5d %.6f %e" $n $v [expr {abs($v - 3.14159265358979**2/6)}]]
}
array set results {}
foreach size {32 64 128} {
    set results($size) [expr {$size ** 3}]
}
foreach k [lsort -integer [array names results]] { puts "$k -> $results($k)" }
set table {}
foreach {a b} {1 2 3 4} { lappend table [list $a $b [expr {$a * $b}]] }
puts $table
puts [join [lmap row $table { join $row , }] ";"]
dict set d x 1
dict set d y 2
dict for {k v} $d { puts "$k=$v" }
set s [string repeat - 20]
puts $s
puts [string map {a A} "banana"]
puts [clock format 0 -format %Y -gmt 1]
proc avg {args} { expr {[tcl::mathop::+ {*}$args] / double([llength $args])} }
puts [avg 1 2 3 4]
puts [expr {int(3.99)}],[expr {round(-0.5)}],[expr {1e-3*1000}]
