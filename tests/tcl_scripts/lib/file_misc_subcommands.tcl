proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t file pathtype /usr
t file pathtype usr
t file pathtype ./usr
t file separator
t file system /
t file volumes
t file exists /
t file isdirectory /
t file isfile /
t file nativename /a/b
t file tail /usr/
t file dirname /usr/
t file extension /usr/lib.so.1
