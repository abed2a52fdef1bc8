proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -inline {<.*>} "<a><b>"
t regexp -inline {<.*?>} "<a><b>"
t regexp -inline {a.*b} "axxbyyb"
t regexp -inline {a.*?b} "axxbyyb"
t regexp -inline {(\d+)(\d*)} "12345"
t regexp -inline {(\d*)(\d+)} "12345"
t regexp -inline {x*} "yyy"
t regexp -inline {(ab|a)(bc|c)?} "abc"
t regexp -inline {[0-9]+|[a-z]+} "abc123"
t regexp -inline {foo|foobar} "foobar"
t regexp -inline {(foo|foobar)x?} "foobarx"
