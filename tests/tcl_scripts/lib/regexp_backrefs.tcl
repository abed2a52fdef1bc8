proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -inline {(\w)\1} "hello"
t regexp -inline {(\w+) \1} "bye bye bird"
t regexp -all -inline {(.)\1} "aabbcd"
t regexp -inline {(a)(b)(c)(d)(e)(f)(g)(h)(i)(j)\10} "abcdefghijj"
t regexp -inline {(a)\12} "a\n"
t regexp -nocase -inline {(a)\1} "aA"
t regsub -all {(.)\1} "aabbcd" {<\1>}
