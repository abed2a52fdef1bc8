proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t file join a b c
t file join a /b c
t file join /a/ b/ c
t file join a {} b
t file join a ./b
t file join /
t file join
t file split /a/b/c
t file split a/b/c
t file split a//b/
t file split /
t file split ""
t file dirname /a/b/c
t file dirname a/b
t file dirname a
t file dirname /a
t file dirname /
t file dirname a/b/
t file dirname ""
t file tail /a/b/c
t file tail a/b/
t file tail /
t file tail c
t file extension a/b.c.d
t file extension a/b
t file extension a.b/c
t file extension .bashrc
t file extension a.
t file rootname a/b.c.d
t file rootname a.b/c
t file rootname .bashrc
t file pathtype /a
t file pathtype a/b
t file nativename a/b
t file separator
