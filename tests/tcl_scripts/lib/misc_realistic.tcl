proc stats {values} {
    set n [llength $values]
    set sum 0.0
    foreach v $values { set sum [expr {$sum + $v}] }
    set mean [expr {$sum / $n}]
    set sorted [lsort -real $values]
    set median [lindex $sorted [expr {$n / 2}]]
    return [dict create n $n mean $mean median $median min [lindex $sorted 0] max [lindex $sorted end]]
}
set s [stats {3.5 1.25 9 4 7.75 2}]
dict for {k v} $s { puts [format "%-6s %8.3f" $k $v] }
set grid {32 64 128 256}
foreach g $grid {
    puts [format "%4d^3 = %9d voxels, spacing %.6f" $g [expr {$g**3}] [expr {2.0/($g-1)}]]
}
puts [join [lmap g $grid {format %03d $g}] ,]
