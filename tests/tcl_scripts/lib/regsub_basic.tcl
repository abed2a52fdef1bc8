proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regsub a banana A
t regsub -all a banana A
t regsub -all {(a)(n)} banana {<\2\1>}
t regsub -all an banana {[&]}
t regsub -all an banana {\&}
t regsub -all an banana {\\}
t regsub -all an banana {\0\0}
t regsub -all an banana {\x}
t regsub -all {(b)?a} banana {<\1>}
t regsub -nocase A banana X
t regsub -all -nocase A BANANA x
t regsub -start 2 -all a banana X
t regsub -start 10 a banana X
t regsub z banana X
t regsub a banana X v
puts $v
t regsub -all a banana X v
puts $v
t regsub z banana X v
puts $v
