proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t glob
t glob -nocomplain
t glob -directory
t glob -types
t glob -tails *.none
t glob -bad x
t glob -nocomplain no_such_dir/*
t glob -nocomplain {{a,b}.no}
t glob -nocomplain -types f -directory no_such_dir *
