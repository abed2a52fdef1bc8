set d [file join [pwd] tmp_globpat]
file delete -force $d
file mkdir $d
foreach n {a1.c a2.c b1.c b10.h readme ab.txt} { close [open [file join $d $n] w] }
foreach p {* *.c a* ?1.c {[ab]1.*} {*.{c,h}} {{a,b}1.c} *1* {[a-b]?.c} z*} {
    puts "$p: [lsort [glob -nocomplain -directory $d -tails $p]]"
}
puts [lsort [glob -directory $d -tails a* b*]]
catch {glob -directory $d nothing*} m
puts [string map [list $d D] $m]
catch {glob -directory $d nothing* none*} m
puts [string map [list $d D] $m]
puts [llength [glob -nocomplain -directory $d -types f *]]
puts [llength [glob -nocomplain -directory $d -types d *]]
file delete -force $d
