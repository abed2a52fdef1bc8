namespace eval n { variable nv 3 }
proc p {} { upvar #0 n::nv local; incr local }
p
puts $n::nv
