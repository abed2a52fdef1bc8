# interp alias/aliases/target and the errors that cross interpreters
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    set ec [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]
    puts [list $code $msg $ec]
    if {$code == 1} {puts "  info: [dict get $opts -errorinfo]"}
}
proc p {args} {return "p got $args"}
proc bad {args} {error "bad: $args"}
proc setx x {set x}
interp create a
try {interp alias a q {} p 1 2}
try {a eval {q 3}}
try {a alias r bad x}
try {a eval {r y}}
try {a eval {catch {r y} m; set m}}
try {lsort [a aliases]}
try {interp aliases a}
try {a alias q}
try {interp alias a q}
try {interp alias a nosuch}
try {interp target a q}
try {interp target a nosuch}
try {interp target a}
try {a alias q {}}
try {a alias q {}}
try {lsort [a aliases]}
try {interp alias {} l1 {} l2}
try {interp alias {} l2 {} l1}
try {interp alias {} l3 {} l3}
try {interp alias {} same {} list x}
try {same y}
try {interp alias {} sx {} setx}
try {sx 1 2}
try {a alias sx setx}
try {a eval sx 1 2}
try {interp alias}
try {interp alias a}
try {interp alias a x y}
try {a alias}
try {interp create b; interp alias b foo a r; interp target b foo}
try {b eval foo z}
try {interp delete a; b eval foo z}
try {interp aliases b}
try {interp alias b dead {} p; b eval {rename dead zombie}; interp aliases b}
try {b eval zombie 1}
try {interp alias b dead}
proc killer {} {interp delete b}
try {interp alias b kill {} killer; b eval kill}
try {interp exists b}
proc retcode {code} {return -code $code ret$code}
interp create c
interp alias c retcode {} retcode
foreach code {0 1 2 5} {try [list c eval retcode $code]}
