# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string length abc
t string length ""
t string length "\u00e9t\u00e9"
t string index abcdef 2
t string index abcdef end
t string index abcdef end-1
t string index abcdef 10
t string index abcdef -1
t string range abcdef 1 3
t string range abcdef 4 end
t string range abcdef -5 1
t string range abcdef 3 2
t string range abcdef 0 99
t string cat a b c
t string cat
t string reverse hello
t string reverse ""
t string repeat ab 3
t string repeat ab 0
t string repeat ab -2
t string repeat ab x
t string bytelength "a\u00e9\u4e2d"
