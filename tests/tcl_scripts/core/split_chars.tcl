# split on one character, on several (repeated ones too), on the default
# white space; empty fields at the ends and between adjacent separators
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
foreach s [list "" a "a b" " a  b " "a\nb\tc\rd e" "a,b,,c," ",,," "abcabc" "x\u00e9y\u00e9" "a\\b\{c" "\n"] {
    t split $s
    t split $s ,
    t split $s {}
    t split $s ",b"
    t split $s "bb"
    t split $s "\u00e9"
    t split $s " ,\n"
    t llength [split $s ,]
}
t split "a1b2c3" 0123456789
t split
t split a b c
