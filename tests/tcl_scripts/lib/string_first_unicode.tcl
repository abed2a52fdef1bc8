# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "caf\u00e9 na\u00efve caf\u00e9"
t string first \u00e9 $s
t string last \u00e9 $s
t string length $s
t string index $s 3
t string range $s 5 9
t string toupper $s
t string first caf $s 1
t string wordend $s 0
t string wordstart $s 7
t string is alpha caf\u00e9
t string is lower caf\u00e9
t string totitle \u00e9cole
