# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string map {< &lt; > &gt; & &amp;} {<a href="x">&</a>}
t string map {\n \\n \t \\t} "a\nb\tc"
t string map {abc 1 ab 2 a 3} abcaba
t string map {aa x} aaaaa
t string map -nocase {HELLO hi} "Hello HELLO hello"
t string map {\u00e9 e} "caf\u00e9"
t string map [list "a b" X] "a b a b"
t string map {x y y z} xyz
