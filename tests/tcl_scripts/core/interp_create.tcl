# interp create/delete/exists/children/eval: results, errors and traces as tclsh
proc try {script} {
    set code [catch {uplevel 1 $script} msg opts]
    set ec [expr {[dict exists $opts -errorcode] ? [dict get $opts -errorcode] : ""}]
    puts [list $code $msg $ec]
    if {$code == 1} {puts "  info: [dict get $opts -errorinfo]"}
}
try {interp}
try {interp frobox}
try {interp create a}
try {interp create a}
try {interp exists a}
try {interp exists nosuch}
try {interp create}
try {interp create}
try {lsort [interp children]}
try {lsort [interp slaves]}
try {interp create {a b}}
try {interp create {a b c}}
try {interp create {nosuch x}}
try {interp children a}
try {interp exists {a b c}}
try {interp create -froboz x}
try {interp create -safe -- -x}
try {interp create b -safe}
try {interp issafe b}
try {interp issafe}
try {interp create x y}
try {interp eval a {set x 42}}
try {a eval {set x}}
try {a eval set y [list 1 2]}
try {a eval {error boom {my info} {MY CODE}}}
try {a eval {set nosuch}}
try {a eval {proc f {} {error inner}; f}}
try {interp eval a {return -code break}}
try {interp eval a {return -code 7 seven}}
try {interp eval a {return -level 2 deep}}
try {interp eval a}
try {a}
try {a foo}
try {interp delete nosuch}
try {interp delete {}}
try {interp delete interp0 interp1 -x}
try {lsort [interp children]}
try {rename b {}; interp exists b}
try {rename a aa; aa eval {set x}}
try {interp exists a}
try {interp delete a; info commands aa}
try {interp create q; q eval {interp create r}; q eval {interp children}}
try {interp eval {q r} {expr {6*7}}}
try {interp delete q; interp exists {q r}}
