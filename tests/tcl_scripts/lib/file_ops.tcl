proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set d [file join [pwd] tmp_file_ops]
file delete -force $d
t file mkdir [file join $d x y]
t file isdirectory [file join $d x y]
t file isdirectory [file join $d x y z]
set f [open [file join $d a.txt] w]
puts -nonewline $f hello
close $f
t file exists [file join $d a.txt]
t file isfile [file join $d a.txt]
t file isfile $d
t file size [file join $d a.txt]
t file type [file join $d a.txt]
t file type $d
t file readable [file join $d a.txt]
t file writable [file join $d a.txt]
t file executable [file join $d a.txt]
t file copy [file join $d a.txt] [file join $d b.txt]
t file copy [file join $d a.txt] [file join $d b.txt]
t file copy -force [file join $d a.txt] [file join $d b.txt]
t file rename [file join $d b.txt] [file join $d c.txt]
t file exists [file join $d b.txt]
t file rename [file join $d nothere] [file join $d z.txt]
t file delete [file join $d x]
t file delete -force [file join $d x]
t file delete [file join $d nothere]
t file size [file join $d nothere]
t file type [file join $d nothere]
t file mtime [file join $d nothere]
t file mkdir [file join $d a.txt]
file stat [file join $d a.txt] st
t set st(size)
t set st(type)
t expr {[file mtime [file join $d a.txt]] > 0}
t file delete -force $d
t file exists $d
t file bogus
t file
t file exists
t file size a b
