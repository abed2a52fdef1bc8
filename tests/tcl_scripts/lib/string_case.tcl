# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string toupper hello
t string toupper hello 1
t string toupper hello 1 3
t string toupper hello end
t string tolower HELLO
t string tolower HELLO 0 1
t string tolower HELLO 3 1
t string totitle "hello WORLD"
t string totitle "hELLO" 2
t string totitle ""
t string toupper "stra\u00dfe"
t string tolower "\u00c9COLE"
t string toupper
t string toupper a 1 2 3
