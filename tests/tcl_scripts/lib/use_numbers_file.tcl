set path [file join [pwd] tmp_numbers.txt]
set f [open $path w]
for {set i 1} {$i <= 10} {incr i} { puts $f "$i [expr {$i * $i}] [expr {sqrt($i)}]" }
close $f
set f [open $path]
set sum 0
set n 0
while {[gets $f line] >= 0} {
    scan $line "%d %d %f" a b c
    incr sum $b
    incr n
}
close $f
puts "n=$n sum=$sum mean=[format %.2f [expr {double($sum)/$n}]]"
set f [open $path]
set data [read $f]
close $f
puts [llength [split [string trim $data] \n]]
puts [lindex [split [string trim $data] \n] end]
file delete $path
