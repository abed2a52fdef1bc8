foreach v {1 0 true false yes no on off TRUE Yes t f y n 2 0.0 1.5} {
    puts "$v -> [expr {$v ? 1 : 0}]"
}
foreach v {o abc "" tr} {
    catch {expr {$v ? 1 : 0}} m
    puts "$v -> $m"
}
