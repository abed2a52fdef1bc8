set x 1
proc set {args} { return "fake set" }
puts [set x 2]
rename set {}
