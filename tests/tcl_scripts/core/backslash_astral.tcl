# \U above U+FFFF: Tcl 8.6 (TCL_UTF_MAX 3) substitutes U+FFFD (split.test split-1.15)
fconfigure stdout -encoding utf-8
puts [split "a\U01f4a9b" {}]
puts [scan "\U01f4a9" %c]
puts [scan "\U0010000" %c]
puts [scan "\U00ffff" %c]
puts [scan "\U0010ffff" %c]
puts [scan "\U00110000" %c]
puts [string length "\U0001F600x"]
puts [scan [subst {\U1F600}] %c]
set s "x\U1f4a9y"
puts [string index $s 1]
