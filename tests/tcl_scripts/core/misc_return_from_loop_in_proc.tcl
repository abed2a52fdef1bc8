proc find {l v} {
    set i 0
    foreach x $l { if {$x eq $v} { return $i }; incr i }
    while 1 { return -1 }
}
puts [find {a b c} c]
puts [find {a b c} z]
proc f2 {} { for {set i 0} {1} {incr i} { if {$i == 5} { return $i } } }
puts [f2]
