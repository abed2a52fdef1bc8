# an element of a scalar: errorCode TCL LOOKUP VARNAME without the name for a proc's
# compiled local, with it elsewhere (top level, namespace, qualified names)
set s 1
catch {set s(1) 2} m; puts "$m | $::errorCode"
proc p {} { set s 1; catch {set s(1) 2} m; puts "$m | $::errorCode" }; p
proc p3 {} { global s; catch {set s(1) 2} m; puts "$m | $::errorCode" }; p3
proc p4 {} { catch {set ::s(1) 2} m; puts "$m | $::errorCode" }; p4
namespace eval ns { variable v 1; catch {set v(1) 2} m; puts "$m | $::errorCode" }
proc p5 {} { set s 1; catch {lappend s(1) 2} m; puts "$m | $::errorCode"; catch {append s(1) 2} m; puts "$m | $::errorCode"; catch {incr s(1)} m; puts "$m | $::errorCode" }; p5
catch {lappend s(1) 2} m; puts "$m | $::errorCode"
catch {array set s {a 1}} m; puts "$m | $::errorCode"
