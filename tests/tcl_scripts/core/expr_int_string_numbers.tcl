set a "  42  "
puts [expr {$a + 0}]
set b "+7"
puts [expr {$b * 2}]
set c "-0x10"
puts [expr {$c + 0}]
set d "1_000"
catch {expr {$d + 0}} m; puts $m
set e "1e2"
puts [expr {$e + 0}]
