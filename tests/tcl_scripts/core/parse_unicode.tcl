set s "héllo wörld"
puts $s
puts [string length $s]
set ü 5
puts ${ü}
