# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string trim "--==abc==--" "-="
t string trimleft "0001200" 0
t string trimright "0001200" 0
t string trim "abcba" ab
t string trim "   " 
t string trim "" x
t string trimleft "\u00e9\u00e9x\u00e9" \u00e9
t string trim "\x00abc\x00"
t string trimright "line\r\n"
t string trim "[string repeat " " 5]x"
