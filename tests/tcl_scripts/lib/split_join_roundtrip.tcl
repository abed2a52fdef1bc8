# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "a,b,,c,"
t split $s ,
t join [split $s ,] ,
t split "a::b::c" ::
t split "one two\tthree\nfour"
t join [split "a b c"] -
t split "abc" ""
t join {1 2 3} " + "
t split "\u00e9\u00e8" ""
t join {} ,
t join {a} ,
t split ",,," ,
