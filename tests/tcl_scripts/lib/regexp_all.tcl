proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -all {a} banana
t regexp -all -inline {a} banana
t regexp -all -inline {(a)(n)?} banana
t regexp -all -indices -inline {an} banana
t regexp -all {x*} abc
t regexp -all -inline {x*} abc
t regexp -all -inline {\w+} "the quick  brown fox"
t regexp -all {} abc
t regexp -all -inline {b*} abbc
t regexp -all {a} banana m
puts $m
t regexp -all -inline -start 2 {a} banana
t regexp -start 3 -inline {a.} banana
t regexp -start 3 -indices -inline {a} banana
t regexp -start 100 {a} banana
t regexp -start -5 {b} banana
