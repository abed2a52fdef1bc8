proc range {n} { if {$n == 0} { return {} }; set l [range [expr {$n - 1}]]; lappend l $n; return $l }
puts [range 10]
