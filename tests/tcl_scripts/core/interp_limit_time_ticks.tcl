# a time limit is checked every -granularity (10) commands, not at the start of an
# eval: an expired one lets a short eval through, then stops a longer one and, once
# exceeded, every eval until it is raised or removed
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    puts [list $code $msg [expr {$code ? [dict get $opts -errorcode] : ""}]]
}
interp create a
a limit time -seconds 2
try {a eval {set x 1}}
try {a eval {proc p {} {}}}
try {a eval {for {set i 0} {$i < 100} {incr i} {p}}}
try {a eval {set x 2}}
try {a eval {set x 3}}
a limit time -seconds {}
try {a eval {set x 4}}
try {a limit time}
a limit commands -value 5
try {a eval {set x 5}}
a limit commands -value {}
try {a eval {set x 6}}
# with -granularity 1 every command checks, the first of an eval too
a limit time -seconds 2 -granularity 1
try {a eval {set x 7}}
a limit time -seconds {}
