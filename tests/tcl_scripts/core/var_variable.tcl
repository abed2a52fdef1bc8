namespace eval ns {
    variable a 1
    variable b 2 c 3
    variable d
    proc get {} { variable a; variable c; return "$a $c" }
    proc setd {} { variable d; set d 4 }
}
puts [ns::get]
puts [info exists ns::d]
ns::setd
puts $ns::d
puts [lsort [info vars ns::*]]
catch {variable} m; puts $m
