# non-ASCII output: UTF-8 whatever the locale
fconfigure stdout -encoding utf-8
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t chan
t chan bogus
t chan names
t lsort [chan names]
t chan names std*
t chan configure stdout -buffering
t chan puts stdout hi
t encoding system
t encoding convertto utf-8 "\u00e9"
t string length [encoding convertto utf-8 "\u00e9"]
t encoding convertfrom utf-8 [encoding convertto utf-8 "\u00e9"]
t encoding convertto iso8859-1 "\u00e9"
t encoding convertto ascii "\u00e9"
t encoding convertfrom bogus x
t encoding
t encoding convertto
t update
t update idletasks
t update x
t vwait
set x 0
after 10 {set x 1}
t vwait x
puts $x
after idle {puts idle-ran}
update
t pid x y
t fcopy
set f [open tmp_fc_src.txt w]; puts $f "hello fcopy"; close $f
set a [open tmp_fc_src.txt]; set b [open tmp_fc_dst.txt w]
puts [fcopy $a $b]
close $a; close $b
set a [open tmp_fc_src.txt]; set b [open tmp_fc_dst.txt w]
puts [fcopy $a $b -size 5]
close $a; close $b
set b [open tmp_fc_dst.txt]; puts [read $b]; close $b
t chan eof stdin
t chan blocked stdin
t chan pending input stdin
t chan truncate stdin
file delete tmp_fc_src.txt tmp_fc_dst.txt
