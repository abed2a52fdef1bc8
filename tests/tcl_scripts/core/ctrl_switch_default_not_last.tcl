puts [switch x {default {set r d} x {set r x}}]
puts [switch y {default {set r d} x {set r x}}]
