array set a {x 1}
set s [array startsearch a]
puts $s
puts [array anymore a $s]
puts [array nextelement a $s]
puts [array anymore a $s]
puts "<[array nextelement a $s]>"
array donesearch a $s
catch {array nextelement a $s} m; puts $m
catch {array startsearch nosuch} m; puts $m
set s2 [array startsearch a]
set s3 [array startsearch a]
puts "$s2 $s3"
