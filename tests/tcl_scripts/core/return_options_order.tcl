# catch's options dict: return's own options first, in their order, then -code and
# -level (Tcl_GetReturnOptions over TclMergeReturnOptions' dict); an error's keys
# after those, each given one keeping its place; a return completed at level 0
# (or through interp eval) keeps its options with its value
# an error's own keys come in an order of their own (which Tcl path set its
# errorCode): here only which keys it has
proc opts {code o} { if {$code == 1} { return [lsort [dict keys $o]] }; return $o }
foreach s {{return - x} {return -a b -c d x} {return -code 0 - x} {return -level 0 -foo 1}
           {return -errorcode E -x 1 y} {return -options {-a 1 -code 0} z} {return -level 1 -q 2 w}
           {return -code error -zz 1 m} {return -level 0 -code break -foo 1 x}
           {return -level 0 -code 5 -foo 1 x} {return -level 0 -foo 1 x}} {
  set c [catch $s m o]
  puts [list $s $c $m [opts $c $o]]
  proc p2 {} "list \[catch {$s} m o\] \$o"
  puts [opts {*}[p2]]
  try $s on ok {m o} {puts "ok $o"} on return {m o} {puts "return $o"} on break {m o} {puts "break $o"} on error {m o} {puts "error [lsort [dict keys $o]]"} on 5 {m o} {puts "5 $o"}
}
interp create a
puts [list [catch {interp eval a {return - x}} m o] $m $o]
puts [list [catch {interp eval a {return -a b -level 0 x}} m o] $m $o]
proc r {} {return -level 0 -foo 1 x}; catch r m o; puts "$m | $o"
catch {eval {return -level 0 -foo 1 x}} m o; puts "$m | $o"
catch {if 1 {return -level 0 -foo 1 x}} m o; puts "$m | $o"
catch {set a [return -level 0 -foo 1 x]} m o; puts "$m | $o"
catch {return -level 0 -code error -foo 1 x} m o; puts "$m | [dict keys $o]"
proc p {} {return -code error -foo 1 x}; catch p m o; puts [dict keys $o]
proc p2 {} {return -code error -foo 1 -errorcode {A B} -bar 2 x}; catch p2 m o; puts [dict keys $o]
catch {return -code error -level 0 -foo 1 -errorinfo hi x} m o; puts [dict keys $o]; puts [dict get $o -errorinfo]
proc p3 {} {p}; catch p3 m o; puts [dict keys $o]
catch {error x} m o; puts [dict keys $o]
proc p4 {} {return -code error -errorline 7 -foo 1 x}; catch p4 m o; puts [dict remove $o -errorinfo -errorstack]
try {p2} on error {m o} {puts [dict keys $o]}
