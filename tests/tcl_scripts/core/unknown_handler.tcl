proc unknown {args} { return "unknown called with: $args" }
puts [foo bar baz]
puts [nosuch]
rename unknown {}
catch {nosuch} m; puts $m
