set d [file join [pwd] tmp_copydirs]
file delete -force $d
file mkdir [file join $d src sub]
foreach n {a b} { set f [open [file join $d src $n.txt] w]; puts $f $n; close $f }
file copy [file join $d src] [file join $d dst]
puts [lsort [glob -directory [file join $d dst] -tails *]]
file mkdir [file join $d into]
file copy [file join $d src a.txt] [file join $d src b.txt] [file join $d into]
puts [lsort [glob -directory [file join $d into] -tails *]]
file rename [file join $d into] [file join $d moved]
puts [file exists [file join $d into]] 
puts [file exists [file join $d moved a.txt]]
catch {file copy [file join $d src a.txt] [file join $d src b.txt] [file join $d src a.txt]} m
puts [string map [list $d D] $m]
file delete -force $d
