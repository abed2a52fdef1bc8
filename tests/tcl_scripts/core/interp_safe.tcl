# interp create -safe: what a safe interpreter has and may do
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    set ec [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]
    puts [list $code $msg $ec]
}
interp create -safe s
foreach cmd {cd exec exit fconfigure file glob open pwd source} {
    puts "$cmd hidden: [expr {$cmd in [s hidden]}] visible: [s eval [list info commands $cmd]]"
}
foreach cmd {set proc puts string list dict interp namespace} {
    puts "$cmd visible: [s eval [list info commands $cmd]]"
}
try {s issafe}
try {s eval {exec ls}}
try {s eval {open /etc/passwd}}
try {s eval {source /etc/passwd}}
try {s eval {exit}}
try {s eval {cd /}}
try {s eval {puts stdout hi}}
try {s eval {info exists env}}
try {s eval {lsort [array names tcl_platform]}}
try {s eval {interp create x}}
try {s eval {interp issafe x}}
try {s eval {interp create -safe y}}
try {s eval {interp hide {} set}}
try {s eval {interp expose {} exec}}
try {s eval {interp marktrusted {}}}
try {s eval {interp invokehidden {} exec ls}}
try {s eval {interp recursionlimit {} 5}}
try {s eval {interp recursionlimit {}}}
try {s eval {interp limit {} commands}}
try {s eval {interp bgerror {}}}
try {s eval {expr {6*7}}}
try {s invokehidden file join a b}
try {interp alias s ok {} string toupper}
try {s eval {ok fine}}
try {interp marktrusted s; interp issafe s}
interp create -safe t
try {interp share {} stdout t}
try {t eval {puts stdout "t may now write"}}
try {interp transfer {} nochan t}
# the hidden subcommands' visible names refuse, even once `file` is exposed
try {s eval {::tcl::file::delete /nonexistent/x}}
try {s eval {::tcl::file::size /etc/passwd}}
try {s eval {::tcl::file::join a b}}
try {s eval {::tcl::encoding::dirs}}
interp create -safe u
u expose file
try {u eval {file delete /nonexistent/x}}
try {u eval {file join a b}}
try {u eval {file split /a/b}}
try {u invokehidden tcl:file:dirname /a/b}
# tclsh's library procs are not loaded into a safe interpreter
foreach cmd {auto_execok auto_load parray tcl_wordBreakAfter} {
    puts "$cmd in safe: [s eval [list info commands $cmd]]"
}
