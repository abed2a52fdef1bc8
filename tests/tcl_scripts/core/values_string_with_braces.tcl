set s "a{b"
puts [list $s]
set t "a}b"
puts [list $t]
set u "{a b}"
puts [list $u]
puts [llength [list $s $t $u]]
