# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format %c 233
t format %c 0x4e2d
t format %c 0xFFFF
t format %c 65536
t format %c -1
t format %c 4294967296
t format %c 2147483648
t format %5c| 0x4e2d
t format %-5s| \u4e2d
t format %.1s \u4e2d\u6587
t string length [format %c 0x1F600]
