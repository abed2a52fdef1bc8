# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <[string map {\x00 \\0} $r]>" }
proc hex {s} { binary scan $s H* h; return $h }
t hex [binary format a5 abc]
t hex [binary format A5 abc]
t hex [binary format a* abc]
t hex [binary format a abc]
t hex [binary format b8 10000000]
t hex [binary format B8 10000000]
t hex [binary format h4 1234]
t hex [binary format H4 1234]
t hex [binary format H3 123]
t hex [binary format c3 {1 2 -1}]
t hex [binary format s2 {1 258}]
t hex [binary format S 258]
t hex [binary format t 258]
t hex [binary format i -2]
t hex [binary format I 1]
t hex [binary format n 1]
t hex [binary format w 1]
t hex [binary format W 1]
t hex [binary format m 1]
t hex [binary format f 1.5]
t hex [binary format r 1.5]
t hex [binary format R 1.5]
t hex [binary format d 1.5]
t hex [binary format q 1.5]
t hex [binary format Q 1.5]
t hex [binary format x3]
t hex [binary format a3X2a a b]
t hex [binary format a5@2a abcde X]
t hex [binary format c* {1 2 3}]
t binary format i2 {1}
t binary format c x
t binary format z 1
t binary format a
t binary format
t binary scan "\x01\x02\x03\x04" c* v
puts $v
t binary scan "\x01\x02\x03\x04" s2 v
puts $v
t binary scan "\x01\x02\x03\x04" S v
puts $v
t binary scan "\xff\xfe" cu2 v
puts $v
t binary scan "\xff\xfe" c2 v
puts $v
t binary scan "\x00\x00\xc0\x3f" f v
puts $v
t binary scan "abc  " A* v
puts <$v>
t binary scan "abc\0\0" A* v
puts <$v>
t binary scan "abc  " a* v
puts <$v>
t binary scan "abc" a4 v
t binary scan "ab" b* v
puts $v
t binary scan "ab" B* v
puts $v
t binary scan "ab" h* v
puts $v
t binary scan "\x01\x02\x03" c1x1c1 a b
puts "$a $b"
t binary scan "\x01\x02\x03" c@2c a b
puts "$a $b"
t binary scan "abcd" a2X1a2 a b
puts "$a $b"
t binary scan abc c5 v
t binary scan abc q v
t binary encode base64 "hello world"
t binary decode base64 aGVsbG8gd29ybGQ=
t binary encode hex "AB"
t binary decode hex 4142
t binary bogus
t binary scan "\x00\x01\x00\x02" Su2 v
puts $v
t binary scan "\x01\x00\x00\x00\x00\x00\x00\x00" w v
puts $v
t binary scan "\x00\x00\x00\x00\x00\x00\xf8\x3f" d v
puts $v
t binary format a "\u00e9"
t string length [binary format a "\u4e2d"]
