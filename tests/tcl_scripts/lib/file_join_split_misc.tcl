proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t file join a b/c d
t file join a/ /b
t file join {} a
t file join a {}
t file join ./a b
t file join a ../b
t file split ./a/b
t file split ../a
t file split a/./b
t file dirname ./a
t file dirname ../a/b
t file dirname a/b/c/
t file tail a/b/c.txt
t file tail a//b
t file extension a/b.tar.gz
t file extension a/b.
t file extension ""
t file rootname a/b.tar.gz
t file rootname ""
t file rootname a/.x
