foreach v {10 0x10 0o10 0b10 010 -0x10 +5 " 42"} {
    puts "$v -> [expr {$v + 0}]"
}
