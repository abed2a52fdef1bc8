proc e {args} { if {[catch {uplevel 1 $args} r o]} { puts "[list $args] -> $r | [dict get $o -errorcode]" } else { puts "[list $args] ok: $r" } }

e open no_such_file.txt
e open no_such_dir/x.txt w
e close nosuch
e gets nosuch
e puts nosuch x
e file size no_such_file.txt
e file bogus
e cd no_such_dir
e glob no_such_*
e exec no_such_cmd_xyz
set code [catch {exec sh -c "exit 4"} m o]; puts "$code $m [lindex [dict get $o -errorcode] 0] [lindex [dict get $o -errorcode] 2]"
e exec sh -c "echo e 1>&2"
e clock format x
e clock bogus
e after bogus
