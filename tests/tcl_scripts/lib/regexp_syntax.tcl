proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -inline {a{2}} aaaa
t regexp -inline {a{2,}} aaaa
t regexp -inline {a{1,3}} aaaa
t regexp -inline {a{1,3}?} aaaa
t regexp -inline {a*?b} aaab
t regexp -inline {a+?} aaa
t regexp -inline {(?:ab)+} ababx
t regexp -inline {(a)(?:b)(c)} abc
t regexp -inline {(a)\1} xaax
t regexp -inline {(a|b)\1} abba
t regexp -inline {x(?=y)} xyxz
t regexp -inline {x(?!y)} xyxz
t regexp -inline {\mfoo\M} "a foo b"
t regexp -inline {\yfoo\y} "afoo foo"
t regexp -inline {o\Y} "foo"
t regexp -inline {\Afoo} "foofoo"
t regexp -inline {foo\Z} "foofoo"
t regexp -inline "a\\{" "a\{"
t regexp -inline {a{x}} "a{x}"
t regexp -inline {a|ab|abc} abcd
t regexp -inline {(a|ab)(c|bcd)} abcd
t regexp -inline {***=a.b*} "xa.b*"
t regexp -inline {(?i)HeLLo} "hello"
t regexp -inline {(?x) h e l l o  # comment} "hello"
t regexp -expanded -inline { (\d+) \s* - } "12 -"
