proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format %d 123456789012345678901234567890
t format %lld 123456789012345678901234567890
t format %lld -123456789012345678901234567890
t format %llx 123456789012345678901234567890
t format %llo 255
t format %llb 5
t format %llu 123456789012345678901234567890
t format %llu -5
t format %#llx -255
t format %20lld| 12345678901234567890
t format %-20lld| -12345678901234567890
t format %020lld 12345678901234567890
t format %x -1
t format %lx -1
t format %hx -1
t format %hd 32768
t format %hu -1
t format %u -9223372036854775808
