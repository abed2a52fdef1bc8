# interp: odd paths, self-targets, qualified alias names, bad option values
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    puts [list $code $msg [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]]
}
try {interp create "\{"}
try {interp eval "\{" x}
try {interp alias {} x {}}
try {interp alias {} {} {} list}
try {interp share {} stdout {}}
try {interp delete}
try {interp cancel nosuch}
try {interp limit nosuch commands}
try {interp invokehidden {} -namespace}
try {interp invokehidden {} -global}
try {interp invokehidden {} -- }
try {interp hide {} {}}
try {interp expose {} {}}
try {interp create k; k eval {namespace delete ::}; k eval {set x 1}}
try {interp create j; interp alias j a j b; interp alias j b j a}
try {interp alias {} ::nons::foo {} list}
try {nons::foo 1}
try {interp debug {} -frame x}
try {interp recursionlimit {} -5}
