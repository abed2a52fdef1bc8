proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
set d [file join [pwd] tmp_globedge]
file delete -force $d
file mkdir [file join $d sub]
close [open [file join $d f.txt] w]
set old [pwd]
cd $d
t lsort [glob */]
t lsort [glob -nocomplain f.txt/]
t glob {}
t lsort [glob {{f,sub}*}]
t glob -directory [file join $d nonexistent] *
t glob -nocomplain -directory [file join $d nonexistent] *
t lsort [glob -join sub {}]
t lsort [glob -types d *]
t lsort [glob -types {d f} *]
cd $old
file delete -force $d
