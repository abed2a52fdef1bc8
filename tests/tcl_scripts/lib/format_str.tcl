# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t format %s abc
t format %10s| abc
t format %-10s| abc
t format %.2s abcdef
t format %5.1s| abc
t format %05s ab
t format %c 65
t format %c 0x263a
t format %5c| 66
t format %-3c| 67
t format %% 
t format abc
t format "%s and %s" x y
t format {%2$s %1$s} world hello
t format {%1$s %1$s %2$s} a b
t format {%*d|} 6 42
t format {%-*d|} 6 42
t format {%.*f} 2 3.14159
t format {%*.*f|} 8 3 3.14159
t format %s [list a {b c}]
t format "%s" "\u00e9"
