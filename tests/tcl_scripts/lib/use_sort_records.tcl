set people {{Alice 30 NY} {bob 25 LA} {Carol 35 NY} {dave 25 SF} {Eve 30 LA}}
puts [lsort -index 0 $people]
puts [lsort -index 0 -nocase $people]
puts [lsort -index 1 -integer $people]
puts [lsort -index 1 -integer -decreasing $people]
puts [lsort -index 2 -unique $people]
foreach p [lsort -dictionary -index 0 $people] { puts [join $p ", "] }
puts [lsearch -all -inline -index 2 $people NY]
puts [lsearch -index 1 -integer -all $people 25]
