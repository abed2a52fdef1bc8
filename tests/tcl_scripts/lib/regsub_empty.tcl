proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regsub -all {x*} abc -
t regsub -all {b*} abc -
t regsub -all {} abc -
t regsub {} abc -
t regsub -all {(?=b)} abc -
t regsub -all {$} abc !
t regsub -all {^} abc !
t regsub -all -line {^} "a\nb" >
t regsub -all -line {$} "a\nb" <
t regsub -all {\m} "one two" |
