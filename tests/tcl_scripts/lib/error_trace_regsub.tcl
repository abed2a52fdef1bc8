set s hello
regsub {l+} $s L r
puts $r
regsub {l+(} $s L r
