set f [open sourced_helper.tmp w]
puts $f {set fromfile 42}
puts $f {proc sp {} { return sp-ok }}
puts $f {return result-of-file}
puts $f {set notreached 1}
close $f
puts [source sourced_helper.tmp]
puts $fromfile [sp] [info exists notreached]
file delete sourced_helper.tmp
catch {source nonexistent_file.tcl} m; puts $m
catch {source} m; puts $m
