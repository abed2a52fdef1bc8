try { error e } on break - on error {m} { puts "shared $m" }
catch {try {error x} finally {error y}} m; puts $m
catch {try {error x} on error {} {error z}} m; puts $m
catch {try {error x} finally} m; puts $m
catch {try} m; puts $m
catch {try {} bogus} m; puts $m
catch {try {} on error {} -} m; puts $m
puts [catch {try {error uncaught}} m]; puts $m
