set a 1; set b 2
unset a b
puts [info exists a][info exists b]
catch {unset a} m; puts $m
unset -nocomplain a
unset -nocomplain
unset
set x(1) 1; set x(2) 2
unset x(1)
puts [array names x]
catch {unset x(9)} m; puts $m
unset x
puts [info exists x]
set -- 5
unset -- --
puts [info exists --]
