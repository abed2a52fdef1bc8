# the options of errors that Tcl raises through return options (error with errorInfo/
# errorCode, throw, the library unknown's invalid command name) list those first
foreach s {nosuch {error x} {error x {} {A B}} {error x {} NONE} {error x info} {throw {A} m} {set nosuchv} {lindex {a b} x} {string repeat}} {
  catch $s m o; puts "$s: [dict keys $o] | [dict get $o -errorcode]"
  proc p2 {} "catch {$s} m o; return \$o"; puts "  p: [dict keys [p2]]"
  try $s on error {m o} {puts "  try: [dict keys $o]"}
}
namespace eval ns { catch {nosuch2 a} m o; puts "ns: [dict keys $o]" }
proc q {} { nosuch3 }; catch q m o; puts "q: [dict keys $o]"
catch {error x {} {}} m o; puts "empty: [dict keys $o] | [dict get $o -errorcode]"
