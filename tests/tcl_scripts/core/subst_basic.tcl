set a 1
puts [subst {a=$a [expr {1+1}] \t|}]
puts [subst -nobackslashes {a=$a \t}]
puts [subst -nocommands {a=$a [expr 1]}]
puts [subst -novariables {a=$a [expr 1]}]
puts [subst -novar -nocom {$a [x] \n}]
