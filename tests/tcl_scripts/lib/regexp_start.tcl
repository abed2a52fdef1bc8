proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "abcabcabc"
t regexp -start 1 -inline {a} $s
t regexp -start 1 -indices -inline {a} $s
t regexp -start 4 -all -inline {abc} $s
t regexp -start 3 -inline {^abc} $s
t regexp -start 3 -inline {\Aabc} $s
t regexp -start end -inline {c} $s
t regexp -start end-2 -indices -inline {b} $s
t regexp -start 2 -all {b} $s
t regexp -all -inline {\ma} "aaa ba"
t regexp -all -inline {\ma} "a b a"
