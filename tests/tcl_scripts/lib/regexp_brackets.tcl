proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -inline {[abc]+} "xxbcaxx"
t regexp -inline {[^abc]+} "abcxyzabc"
t regexp -inline {[a-cx-z]+} "--abzyx--"
t regexp -inline {[]a]+} "]a]b"
t regexp -inline {[^]a]+} "]a]bcd"
t regexp -inline {[-a]+} "a-a-b"
t regexp -inline {[a-]+} "a-a-b"
t regexp -inline {[.]+} "a...b"
t regexp -inline {[*+?]+} "a*+?b"
t regexp -inline {[\\]+} {a\\b}
t regexp -inline {[$^]+} {a$^b}
t regexp -inline {[[:alpha:]_][[:alnum:]_]*} "9_abc1 x"
t regexp -inline {[[:digit:]-]+} "tel 555-1234"
t regexp -nocase -inline {[a-c]+} "xABCx"
t regexp -inline {[[:<:]]b} "ab b"
t regexp -inline {b[[:>:]]} "bb b"
