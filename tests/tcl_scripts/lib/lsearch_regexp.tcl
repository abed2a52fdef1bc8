proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set l {alpha beta gamma delta epsilon}
t lsearch -regexp $l {^[bg]}
t lsearch -regexp -all $l {a$}
t lsearch -regexp -all -inline $l {^.{5}$}
t lsearch -regexp -nocase {Alpha BETA} {^beta$}
t lsearch -regexp -not -all -inline $l {e}
t lsearch -regexp $l {(}
t lsearch -regexp -start 2 $l {a}
t lsearch -glob -all -inline $l {*[lt]a}
t lsearch -exact -all {a b a B} a
t lsearch -exact -nocase -all {a b a B} b
