for {set i 0} {$i < 3} {incr i} {
    foreach j {a b c} {
        if {$j eq "b"} continue
        if {$i == 2} break
        puts $i$j
    }
}
set n 0
while 1 { while 1 { break }; incr n; if {$n > 2} break }
puts $n
