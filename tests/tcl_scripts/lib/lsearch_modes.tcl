proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set l {apple banana cherry apricot}
t lsearch $l banana
t lsearch $l ap*
t lsearch -glob $l *an*
t lsearch -exact $l ap*
t lsearch -regexp $l {^c}
t lsearch -all $l ap*
t lsearch -inline $l ap*
t lsearch -all -inline $l ap*
t lsearch -not $l ap*
t lsearch -all -not -inline $l ap*
t lsearch $l zzz
t lsearch -inline $l zzz
t lsearch -nocase {Apple Banana} banana
t lsearch -start 1 {a b a b} a
t lsearch -start end {a b a b} b
t lsearch -all -start 1 {a b a b} a
t lsearch -bogus $l a
t lsearch $l
