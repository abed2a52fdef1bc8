foreach v {abc 1.5 "" 09 0x 1e3 " " 1_0 0b2 --1} {
    set x $v
    catch {incr x} m
    puts "<$v> $m"
}
