foreach x {1 2 3} { set c [catch {break}]; puts "$x $c" }
foreach x {1 2} { catch { if {$x == 1} continue }; puts "after $x" }
