# Each script evaluated as a unit of its own in a frame (eval, catch or if of a
# non-literal body, uplevel 0, namespace eval) logs an error again when it
# leaves: the frame's CALL once more (TclLogCommandInfo per bytecode unit);
# a namespace eval's frame is CALL {namespace eval ...}.  INNER entries name
# bytecode in tclsh, commands here: printed as "-".
proc st {l} { set out {}; foreach {k v} $l { lappend out $k [expr {$k eq "INNER" ? "-" : $v}] }; return $out }
proc n2 {} { set s {error foo}; catch $s m o; st [dict get $o -errorstack] }
proc n3 {} { catch {eval {error foo}} m o; st [dict get $o -errorstack] }
proc n4 {} { set s {error foo}; catch {if 1 $s} m o; st [dict get $o -errorstack] }
proc n5 {} { catch {if 1 {error foo}} m o; st [dict get $o -errorstack] }
proc n6 {} { catch {uplevel 0 {error foo}} m o; st [dict get $o -errorstack] }
proc n9 {} { catch {namespace eval ::nsx {error foo}} m o; st [dict get $o -errorstack] }
proc na {} { catch {eval {eval {error foo}}} m o; st [dict get $o -errorstack] }
proc nb {} { eval {error foo} }; proc nc {} { catch nb m o; st [dict get $o -errorstack] }
proc nd {} { set s {error foo}; catch {eval $s} m o; st [dict get $o -errorstack] }
foreach n {n2 n3 n4 n5 n6 n9 na nc nd} { puts "$n: [$n]" }
catch {eval {error foo}} m o; puts "top: [st [dict get $o -errorstack]]"
catch {namespace eval ::x {error foo}} m o; puts "ns top: [st [dict get $o -errorstack]]"
catch {namespace eval ::x {namespace eval y {error foo}}} m o; puts "ns2 top: [st [dict get $o -errorstack]]"
proc pn {} {namespace eval ::x {error foo}}; catch pn m o; puts "pn: [st [dict get $o -errorstack]]"
proc pn2 {} {namespace eval ::x {set s {error foo}; eval $s}}; catch pn2 m o; puts "pn2: [st [dict get $o -errorstack]]"
catch {namespace eval ::x {error foo bar}} m o; puts "ns logged: [st [dict get $o -errorstack]]"
namespace eval ::x {catch {error foo} m o; puts "in ns: [st [dict get $o -errorstack]]"}
namespace eval ::x {set s {error foo}; catch $s m o; puts "in ns var: [st [dict get $o -errorstack]]"}
proc pq {} {namespace eval ::x {catch {error foo} m o; st [dict get $o -errorstack]}}; puts "pq: [pq]"
