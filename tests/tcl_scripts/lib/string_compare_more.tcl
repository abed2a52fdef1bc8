# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string compare a b
t string compare b a
t string compare "" a
t string compare a ""
t string compare abc ab
t string compare ab abc
t string compare A a
t string compare -nocase A a
t string compare -nocase -length 0 abc xyz
t string compare -length 3 abcx abcy
t string compare -length -1 abcx abcy
t string compare \u00e9 e
t string equal -nocase \u00c9 \u00e9
t string compare -le 1 ab ac
t string compare -no A a
