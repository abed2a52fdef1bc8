# interp hide/expose/invokehidden/hidden and recursionlimit, bgerror, debug
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    set ec [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]
    puts [list $code $msg $ec]
    if {$code == 1} {puts "  info: [dict get $opts -errorinfo]"}
}
interp create a
a eval {proc hello {who} {return "hello $who"}; namespace eval ns {proc x {} {}}}
try {a hidden}
try {a hide hello}
try {a hidden}
try {a eval {hello you}}
try {a invokehidden hello you}
try {interp invokehidden a hello me}
try {a invokehidden nosuch}
try {a invokehidden}
try {a invokehidden -global hello g}
try {a invokehidden -namespace ns hello n}
try {a hide nosuch}
try {a hide ns::x}
try {a hide ns::x y}
try {a hide hello again}
try {a eval {proc hello2 {} {}}; a hide hello2 hello}
try {a expose hello hi}
try {a eval {hi there}}
try {a expose hello}
try {a expose hi x::y}
try {a hide hi h1; a expose h1}
try {a eval {h1 back}}
try {a hide}
try {a expose}
try {interp hide a}
try {interp expose a}
try {interp hidden a b}
try {a hide set}
try {a invokehidden set x 2}
try {a expose set}
try {a eval {set x}}
try {a recursionlimit}
try {a recursionlimit 0}
try {a recursionlimit x}
try {a recursionlimit 4294967296}
try {a recursionlimit 50}
try {a eval {proc r {n} {r [incr n]}; list [catch {r 0} m] $m}}
try {a recursionlimit}
try {interp recursionlimit foo bar baz}
try {a bgerror}
try {a bgerror {}}
try {a bgerror {myhandler arg}}
try {interp bgerror a}
try {interp bgerror}
try {a debug}
try {interp debug a -frame}
try {interp debug a -frames}
try {interp debug a -frame 1}
try {interp debug a -frame 0}
try {interp marktrusted}
try {a issafe}
