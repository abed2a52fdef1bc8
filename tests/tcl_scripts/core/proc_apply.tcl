puts [apply {{x y} { expr {$x * $y} }} 3 4]
puts [apply {{x {y 10}} { expr {$x + $y} }} 1]
puts [apply {args { llength $args }} a b c]
namespace eval ns { variable v nsvar }
puts [apply {{} { variable v; return $v } ns}]
catch {apply {{x} {}} } m; puts $m
catch {apply {a b c d}} m; puts $m
set sq {{x} {expr {$x*$x}}}
puts [apply $sq 5]
