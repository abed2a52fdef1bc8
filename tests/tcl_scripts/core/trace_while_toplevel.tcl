set i 0
catch {
while {$i < 3} {
    incr i
    if {$i == 2} { error "i is 2" }
}
}
puts $::errorInfo
