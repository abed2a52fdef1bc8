proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regsub -all o "foo boo" 0 out
puts $out
t regsub -all x "foo" y out
puts $out
t regsub o "foo" 0 out
puts $out
t regsub -all {(f)(o+)} "foo fooo" {\2\1} out
puts $out
t regsub -all -start 4 o "foo boo" 0 out
puts $out
