if {1} {puts a}
if 0 {puts b} else {puts c}
if 0 {puts d} elseif 1 {puts e} else {puts f}
if 0 then {puts g} elseif 0 then {puts h} else {puts i}
if {2 > 1} then {puts j}
puts [if 0 {set x 1}]
puts [if 1 {set x 2}]
if 0 {} {puts implicit-else}
set c 1
if $c {puts dyn}
if {"yes"} {puts yes}
if {"off"} {} else {puts off}
