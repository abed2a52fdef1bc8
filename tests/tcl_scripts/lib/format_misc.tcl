proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format "%5.1f%%" 99.44
t format "%-5s|%5s|" ab cd
t format "%x %X %o" 3054 3054 3054
t format "%e" 0.000123456
t format "%g %g %g %g" 0.0001 0.00001 123456 1234567
t format "%.0e %.1e" 12345 12345
t format "%#.3g %#x" 1 0
t format "%c%c%c" 0x48 0x69 0x21
t format "%s" {}
t format "%d%%" 50
t format "%3d|%-3d|%03d" 7 7 7
t format "%.2f" 2.675
t format "%.3f" -0.0005
t format "%5s" [format %.2f 1.005]
t format "%d" 0b1010
t format "%d" 0o17
t format "%d" " 42 "
t format "%s %s" [list a b] [dict create k v]
