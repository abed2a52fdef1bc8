proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regsub -all {\s+} "a   b \t c" " "
t regsub -all {^\s+|\s+$} "  trim me  " ""
t regsub -all {(\w+) (\w+)} "hello world foo bar" {\2 \1}
t regsub -all {[aeiou]} "education" {[&]}
t regsub -all {.} "abc" {&&}
t regsub -all -nocase {HELLO} "Hello hello HELLO" hi
t regsub -all {\d+} "a1b22c333" {<&>}
t regsub -all {(\d)(?=(\d\d\d)+$)} "1234567" {\1,}
t regsub {(a)(b)(c)(d)(e)(f)(g)(h)(i)(j)} abcdefghij {\9\8\1\0}
t regsub -all {\\} {a\b\c} /
t regsub -all {&} "a&b" {\&\&}
