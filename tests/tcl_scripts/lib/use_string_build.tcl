set s ""
for {set i 0} {$i < 20} {incr i} { append s [format %02x [expr {$i * 13 % 256}]] }
puts $s
puts [string length $s]
puts [string toupper [string range $s 0 9]]
puts [string map {0 _ a A} $s]
puts [regsub -all {(..)} $s {\1 }]
puts [llength [regexp -all -inline {..} $s]]
