set args [list puts "hello world"]
eval $args
eval [list set v {a b c}]
puts [llength $v]
eval puts {{braced arg}}
