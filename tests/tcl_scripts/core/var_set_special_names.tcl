set "a b" 1
puts [set "a b"]
set {} empty
puts [set {}]
set ::x::y 1
puts [info exists ::x::y]
