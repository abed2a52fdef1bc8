foreach x {1 2 3} { if {$x == 2} { eval break }; puts $x }
foreach x {1 2 3} { eval {if {$x == 2} continue}; puts $x }
