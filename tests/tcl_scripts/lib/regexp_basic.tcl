proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp {a+} xaaay
t regexp {a+} xyz
t regexp {(a+)(b*)} xaabby m s1 s2
puts "$m|$s1|$s2"
t regexp {(x)?y} y m s1
puts "<$m> <$s1>"
t regexp -inline {(\d+)-(\d+)} "call 555-1234 now"
t regexp -inline {z} abc
t regexp -indices {(b+)} abbbc m s1
puts "$m $s1"
t regexp -indices -inline {(x)?(b)} ab
t regexp -nocase {ABC} xabcx
t regexp -- {-a} x-a
t regexp {^abc$} abc
t regexp {^abc$} "abc\n"
t regexp {.} "\n"
t regexp {[^a]} "\n"
