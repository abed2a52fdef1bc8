proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t exec echo hello world
t exec echo -n abc
t exec -keepnewline echo hi
t exec sh -c {printf "a\nb\n"}
t exec sh -c "echo out; exit 2"
t exec sh -c "exit 1"
t exec sh -c "echo err 1>&2"
t exec -ignorestderr sh -c "echo ok; echo err 1>&2"
t exec sh -c "echo x; echo y 1>&2" 2>@1
t exec echo abc | tr a-z A-Z
t exec tr a-z A-Z << hello
t exec no_such_program_xyz
t exec
t exec echo a |
set path [file join [pwd] tmp_exec_out.txt]
t exec echo redirected > $path
set f [open $path]; puts [read $f]; close $f
t exec echo more >> $path
set f [open $path]; puts [read $f]; close $f
t exec cat < $path
file delete $path
