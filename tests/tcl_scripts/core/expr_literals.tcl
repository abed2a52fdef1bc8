puts [expr {0x1F}] [expr {0o17}] [expr {0b1011}] [expr {017}] [expr {0}]
puts [expr {1e3}] [expr {1.5e-3}] [expr {.5}] [expr {5.}] [expr {1E2}]
puts [expr {0xff + 0XFF}]
puts [expr {"0x10" + 1}]
puts [expr {" 7 " * 2}]
catch {expr {08}} m; puts $m
catch {expr {0x}} m; puts $m
