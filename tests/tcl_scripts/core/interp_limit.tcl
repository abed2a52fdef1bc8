# interp limit: options, errors, and a runaway child stopped by its limit
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    set ec [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]
    puts [list $code $msg $ec]
}
interp create a
try {interp limit}
try {interp limit a}
try {interp limit a foo}
try {interp limit {} commands -value 10}
try {interp limit {} time -seconds 1}
try {lsort -stride 2 [interp limit a commands]}
try {lsort -stride 2 [interp limit a time]}
try {interp limit a commands -granularity}
try {interp limit a commands -granularity 0}
try {interp limit a commands -granularity x}
try {interp limit a commands -value -1}
try {interp limit a commands -foo 1}
try {interp limit a commands -value 10 -granularity}
try {interp limit a time -foo 1}
try {interp limit a time -seconds -1}
try {interp limit a time -millis -1}
try {interp limit a time -seconds 1 -millis 1500}
try {list [a limit time -seconds] [a limit time -millis]}
try {a limit time -seconds {}}
try {a limit time}
try {a limit}
try {a eval {proc spin {} {while 1 {}}}}
try {a limit time -seconds [expr {[clock seconds] + 1}]}
try {a eval spin}
try {a limit time -seconds {}}
try {a eval {set x after}}
try {a limit commands -value 100}
try {a eval {proc count {} {for {set i 0} {$i < 1000000} {incr i} {pid}}; count}}
try {a eval {set y 1}}
try {a limit commands -value {}}
try {a eval {set y 2}}
