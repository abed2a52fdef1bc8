proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d [file join [pwd] tmp_glob]
file delete -force $d
file mkdir [file join $d sub]
foreach n {a.txt b.txt c.log .hidden} { close [open [file join $d $n] w] }
close [open [file join $d sub inner.txt] w]
t lsort [glob -directory $d *]
t lsort [glob -directory $d *.txt]
t lsort [glob -directory $d -tails *]
t lsort [glob -directory $d -tails {*.{txt,log}}]
t lsort [glob -directory $d -tails -types f *]
t lsort [glob -directory $d -tails -types d *]
t lsort [glob -directory $d -tails .*]
t lsort [glob -directory $d -tails */*.txt]
t lsort [glob -directory $d -tails {[ab].txt}]
t glob -directory $d *.none
t glob -nocomplain -directory $d *.none
t lsort [glob -nocomplain -directory $d -tails *.none *.log]
t glob -tails *
t glob -bogus
t lsort [glob -path [file join $d a] -tails *]
set old [pwd]
cd $d
t lsort [glob *.txt]
t lsort [glob sub/*]
cd $old
file delete -force $d
