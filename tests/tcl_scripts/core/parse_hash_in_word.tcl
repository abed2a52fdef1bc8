puts a#b
set x #notcomment
puts $x
puts [list #a b]
