# string map plans: one-character keys (str.translate), first pair wins, -nocase, bad maps
puts [string map {a b c d} abcabc]
puts [string map {a b a c} aaa]
puts [string map {a bb b a} abab]
puts [string map {ab x a y} abaab]
puts [string map {a {} b c} abcab]
puts [string map -nocase {a b C d} AbcA]
puts [string map {é e ü u} éüx]
puts [string map {"" x a y} aaa]
proc p {s} { return [list [string map {a b c d} $s] [string map {1 one 2 two} $s]] }
puts [p abc12]
catch {string map {a b c} abc} m; puts $m
proc q {} { string map {a b c} abc }
catch q m; puts $m; puts $::errorInfo
puts [string map {a c c d} aacc]
puts [string map {a b b a} abba]
puts [string map {x yx} xxx]
puts [string map {1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 0} 1234567890]
puts [string map {a 1 b 2 c 3 d 4 e 5 f 6 g 7 h 8 i 9 j 0} abcdefghij]
