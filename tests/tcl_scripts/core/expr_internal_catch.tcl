# catch sees errors raised inside inline-compiled expressions; bignums to double (issue 18)
set a [expr {2**2000}]
puts [catch {expr {$a*1.5}} m] ; puts $m
puts [catch {expr {fmod(inf,1)}} m]; puts $m
puts [catch {set env() 1} m]; puts $m
proc p {} { set a [expr {2**2000}]; list [catch {expr {$a*1.5}} m] $m [catch {expr {fmod(inf,1)}} m] $m }
puts [p]
puts [catch {expr {(2**100000)/3.0}} m]; puts [string range $m 0 30]
puts [catch {expr {double(2**100000)}} m]; puts [string range $m 0 60]
puts [catch {expr {2**100000 > 1.5}} m]; puts $m
puts [catch {expr {int(1e400)}} m]; puts $m
puts [catch {expr {$a + 1.0}} m]; puts $m
puts [catch {expr {$a ** 0.5}} m]; puts $m
puts [catch {expr {sqrt($a)}} m]; puts $m
puts [catch {expr {log($a)}} m]; puts $m
puts [catch {expr {$a / 1e-300}} m]; puts $m
puts [catch {expr {1.5 ** $a}} m]; puts $m
puts [catch {expr {-$a * 1.5}} m]; puts $m
puts [catch {expr {$a == 1.5}} m]; puts $m
puts [catch {expr {hypot($a, 1)}} m]; puts $m
puts [catch {expr {atan2($a, 1)}} m]; puts $m
puts [catch {expr {fmod($a, 1.5)}} m]; puts $m
puts [catch {expr {round(1e400)}} m]; puts $m
puts [catch {expr {entier(inf)}} m]; puts $m
puts [catch {expr {$a % 1.5}} m]; puts $m
puts [catch {expr {exp(1e10)}} m]; puts $m
puts [catch {expr {1e308*10}} m]; puts $m
puts [catch {expr {fmod(1,0)}} m]; puts $m
puts [catch {expr {fmod(1,inf)}} m]; puts $m
