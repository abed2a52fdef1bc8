proc level1 {} { level2 a b }
proc level2 {x y} { expr {$x + $y} }
puts -nonewline "partial"
level1
