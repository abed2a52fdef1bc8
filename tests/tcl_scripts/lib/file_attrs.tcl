set path [file join [pwd] tmp_attrs.txt]
set f [open $path w]; puts $f hi; close $f
file stat $path st
puts "$st(size) $st(type) [expr {$st(nlink) >= 1}]"
puts [lsort [array names st]]
file lstat $path lst
puts $lst(type)
puts [file owned $path]
puts [expr {[file atime $path] > 0}]
file mtime $path 1000000000
puts [file mtime $path]
puts [file attributes $path -permissions]
file attributes $path -permissions 0600
puts [file attributes $path -permissions]
file delete $path
catch {file stat $path st} m
puts $m
