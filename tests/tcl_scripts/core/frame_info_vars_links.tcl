# info vars in a proc lists links (global, upvar, element) even when their target is unset, not unset locals
proc p {} {global zzz; info vars}
puts [p]
proc q {} {upvar #0 yyy y; info vars}
puts [q]
proc r {} {set a 1; unset a; info vars}
puts [r]
proc s {} {upvar #0 arr(1) e; info vars}
puts [s]
proc t {} {global zzz; info locals}
puts [t]
proc a {} {set c 1; b}
proc b {} {upvar c x; unset x; info vars}
puts [a]
