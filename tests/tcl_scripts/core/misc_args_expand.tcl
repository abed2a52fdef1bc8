proc sum {args} { set s 0; foreach x $args { incr s $x }; return $s }
set nums {1 2 3 4}
puts [sum {*}$nums]
puts [sum {*}$nums 10 {*}{20 30}]
