# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t string is true yes
t string is true no
t string is false off
t string is false of
t string is boolean tr
t string is boolean o
t string is boolean TRUE
t string is boolean " true"
t string is integer +5
t string is integer " -5 "
t string is integer 5.0
t string is integer 1e2
t string is double 1e2
t string is double .
t string is double 1.
t string is double 1e
t string is double -inf
t string is double nan
t string is list "a b c"
t string is list "a \"b"
t string is list "{a} b"
t string is list "{a}b"
t string is wordchar "abc_123"
t string is wordchar "a-b"
t string is xdigit DEADbeef
t string is xdigit 0x1f
t string is ascii "abc\u0080"
t string is space "\u2003\t\n"
t string is print "a b"
t string is graph "a b"
t string is control "\x7f"
t string is punct "()-_"
t string is punct "+<>="
