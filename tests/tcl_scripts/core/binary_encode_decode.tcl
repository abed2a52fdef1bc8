# binary encode/decode as tclBinary.c (Tcl 8.6): exact format and option names,
# -maxlen/-wrapchar checks, uuencode, and the decoders' rules for whitespace,
# padding and bad characters (-strict: the character and its position)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"} else {binary scan $r H* h; set r "$r|$h"}; puts "[list $args] -> <$r>" }
proc t2 {args} { uplevel 1 $args }
t binary encode hex
t binary encode hex a b
t binary encode hex abc
t binary encode base64
t binary encode base64 -maxlen 2 abc
t binary encode base64 -max 2 abc
t binary encode base64 -m 2 abc
t binary encode base64 -maxlen abc
t binary encode base64 -maxlen -1 abc
t binary encode base64 -maxlen 0 abc
t binary encode base64 -maxlen 4294967297 abc
t binary encode base64 -maxlen 1.5 abc
t binary encode base64 -wrapchar X -maxlen 2 abcdef
t binary encode base64 -wrapchar "" -maxlen 2 abcdef
t binary encode base64 -wrapchar XY -maxlen 3 abcdef
t binary encode base64 -bogus 1 abc
t binary encode base64 -maxlen 2 -maxlen 3 abcdefgh
t binary encode base64 -maxlen
t binary encode uuencode abc
t binary encode uuencode -maxlen 4 abc
t binary encode uuencode -maxlen 86 abc
t binary encode uuencode -maxlen 10 abcdefghijklmnop
t binary encode uuencode -wrapchar X abc
t binary encode uuencode -wrapchar a abc
t binary encode uuencode {}
t binary encode bogus abc
t binary encode b abc
t binary encode h abc
t binary decode hex 616
t binary decode hex "61 62"
t binary decode hex -strict "61 62"
t binary decode hex -strict 616
t binary decode hex zz
t binary decode hex -strict zz
t binary decode hex 6z
t binary decode hex -s 61
t binary decode hex -bogus 61
t binary decode hex a b c
t binary decode base64 YWJj
t binary decode base64 YWJ
t binary decode base64 -strict YWJ
t binary decode base64 "YW Jj"
t binary decode base64 -strict "YW Jj"
t binary decode base64 YW=j
t binary decode base64 "YWJj\n"
t binary decode base64 "!!!!"
t binary decode base64 -strict "!!!!"
t binary decode base64 YQ==
t binary decode base64 YQ=
t binary decode base64 YQ
t binary decode base64 -strict YQ
t binary decode base64 Y
t binary decode base64 ====
t binary decode base64 YWJjZA==YQ==
t binary decode uuencode "#86)C\n"
t binary decode uuencode "#86)C"
t binary decode uuencode -strict "#86)C"
t binary decode uuencode "!!!"
t binary decode uuencode ""
t binary decode bogus x
t binary decode
t binary encode
t binary decode hex
t binary f a
t binary encode base abc
t binary enc hex a
t binary decode hex -str 61
t binary decode base64 -strict Y
t binary decode base64 -strict YQ=x
t binary decode base64 YQ==YWJj
t binary decode base64 -strict YQ==YWJj
t binary decode base64 YQ=x
t binary decode base64 Y===
t binary decode base64 "YQ==
"
t binary decode base64 -strict "YQ==
"
t binary decode base64 -strict "YWJj
"
t binary encode uuencode -wrapchar "\r\n" abc
t binary encode uuencode -wrapchar "" abc
t binary encode uuencode -wrapchar " " abc
t binary encode uuencode -wrapchar "\n\n" abc
t binary encode uuencode -wrapchar "\t\n" abc
t binary encode uuencode -wrapchar "\n\t" abc
t binary encode uuencode -maxlen 5 abcdefgh
catch {binary encode base64 -maxlen -1 a} m o; puts [dict get $o -errorcode]
catch {binary decode base64 -strict !} m o; puts [dict get $o -errorcode]
catch {binary encode uuencode -wrapchar x a} m o; puts [dict get $o -errorcode]
# pseudo-random strings (a fixed LCG) through every decoder, strict and not
set seed 12345
proc rnd {n} { global seed; set seed [expr {($seed * 1103515245 + 12345) % 2147483648}]; expr {$seed % $n} }
foreach {kind alphabet} {base64 "ABCab01+/=  =\n!" hex "0123456789abcDEF \nxg" uuencode "#86)C!\"`M \n~a"} {
  for {set j 0} {$j < 60} {incr j} {
    set s ""
    for {set k [rnd 14]} {$k > 0} {incr k -1} { append s [string index $alphabet [rnd [string length $alphabet]]] }
    t binary decode $kind $s
    t binary decode $kind -strict $s
  }
}
for {set j 0} {$j < 40} {incr j} {
  set d ""
  for {set k [rnd 40]} {$k > 0} {incr k -1} { append d [format %c [rnd 256]] }
  foreach kind {base64 uuencode hex} { t binary decode $kind [t2 binary encode $kind $d] }
  t binary encode uuencode -maxlen [expr {5 + [rnd 30]}] $d
  t binary encode base64 -maxlen [rnd 9] -wrapchar [lindex {X {} \n \r\n} [rnd 4]] $d
}
