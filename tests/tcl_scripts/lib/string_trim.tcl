# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string trim "  abc  "
t string trim "xxabcxx" x
t string trim "xyabcyx" xy
t string trimleft "  abc  "
t string trimleft "aabca" a
t string trimright "  abc  "
t string trimright "abcaa" a
t string trim "\t\n abc \r\n"
t string trim abc ""
t string trim "\u00a0abc\u00a0"
t string trim
t string trim a b c
