set init {set i 0}
set test {$i < 3}
set next {incr i}
for $init $test $next { puts $i }
