# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "Abc 123 _x-y \u00e9t\u00e9 !?"
foreach c {alpha digit alnum upper lower space punct xdigit graph print blank cntrl} {
  puts "$c: [regexp -all -inline "\[\[:$c:\]\]+" $s]"
}
t regexp -all -inline {\d+} $s
t regexp -all -inline {\D+} "a1b22c"
t regexp -all -inline {\s} "a b\tc"
t regexp -all -inline {\S+} "a b\tc"
t regexp -all -inline {\w+} $s
t regexp -all -inline {\W+} $s
t regexp -all -inline {[\d\s]+} "a1 2b"
t regexp -all -inline {[^[:alpha:][:space:]]+} $s
t regexp -inline {[[.hyphen.]]} a-b
t regexp -inline {[[=e=]]} xey
