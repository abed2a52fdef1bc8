# a time limit is checked every -granularity (10) commands, not at the start of an
# eval: an expired one lets a one-command eval through; with -granularity 1 the
# first command checks it
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    puts [list $code $msg [expr {$code ? [dict get $opts -errorcode] : ""}]]
}
interp create a
a limit time -seconds 2
try {a eval {set x 1}}
a limit time -seconds 2 -granularity 1
try {a eval {set x 2}}
a limit time -seconds {}
try {a eval {set x 3}}
try {a limit time}
