# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string repeat = 10
t string repeat abc 1
t string repeat "" 5
t string length [string repeat xy 1000]
t string reverse "abc def"
t string reverse "\u00e9a"
t string reverse [string reverse hello]
t string repeat a 1 2
