set path [file join [pwd] tmp_large.txt]
set f [open $path w]
for {set i 0} {$i < 3000} {incr i} { puts $f "line $i [string repeat x [expr {$i % 50}]]" }
close $f
puts [file size $path]
set f [open $path]
set n 0
set total 0
while {[gets $f l] >= 0} { incr n; incr total [string length $l] }
close $f
puts "$n $total"
set f [open $path]
set chunk [read $f 5000]
puts [string length $chunk]
puts [string length [read $f]]
close $f
set f [open $path]
seek $f -20 end
puts [read $f]
close $f
file delete $path
