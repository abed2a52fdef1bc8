set rows {{sphere 0.1591 125000} {cylinder 0.0213 125000} {hyperboloid 1.25e-3 50000}}
puts [format "%-12s %10s %8s" name value n]
puts [string repeat - 32]
foreach r $rows {
    lassign $r name value n
    puts [format "%-12s %10.4f %8d" $name $value $n]
}
puts [format "total %d rows, max %.3e" [llength $rows] [lindex [lsort -real -decreasing -index 1 $rows] 0 1]]
