proc p {} {set a 1
   error oops
}
catch p m o
puts [dict get $o -errorinfo]
