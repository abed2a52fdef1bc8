# return codes and break/continue values cross interp eval (a top level), aliases and invokehidden (as they are)
interp create a
interp eval a {proc retcode {code} {return -code $code ret$code}}
set res {}
for {set code -1} {$code<=5} {incr code} {
    lappend res [catch {interp eval a retcode $code} msg] $msg
}
puts $res
proc MyTestAlias {code} { return -code $code ret$code }
interp alias a Test {} MyTestAlias
set res {}
for {set code -1} {$code<=5} {incr code} {
    lappend res [interp eval a [list catch [list Test $code] msg]]
    lappend res [interp eval a {set msg}]
}
puts $res
set res {}
for {set code -1} {$code<=5} {incr code} {
    lappend res [catch {a eval [list Test $code]} msg] $msg
}
puts $res
puts [list [catch {interp eval a break} m] $m]
puts [list [catch {interp eval a {return -code break x}} m] $m]
puts [list [catch {interp eval a {return -level 2 x}} m o] $m $o]
proc brk {} { return -code break b }
proc lvl2 {} { return -level 2 deep }
proc cont {} { return -code continue c }
proc err {} { return -code error -errorcode {X Y} bad }
proc r5 {} { return -code 5 five }
foreach n {brk lvl2 cont err r5} { interp alias a $n {} $n }
puts [interp eval a {set r {}; foreach i {1 2 3} { lappend r $i; brk }; set r}]
puts [interp eval a {set r {}; foreach i {1 2 3} { cont; lappend r $i }; set r}]
puts [interp eval a {proc p {} { lvl2; return notreached }; proc q {} { set x [p]; return "q:$x" }; q}]
puts [interp eval a {list [catch brk m] $m [catch cont m] $m [catch r5 m] $m}]
puts [interp eval a {list [catch err m o] $m [dict get $o -errorcode]}]
puts [list [catch {interp eval a brk} m] $m]
puts [list [catch {interp eval a lvl2} m] $m]
puts [list [catch {interp eval a {proc z {} {lvl2; return no}; z}} m] $m]
puts [list [catch {interp eval a r5} m] $m]
interp eval a {proc retcode {code} {return -code $code ret$code}}
interp hide a retcode
set res {}
for {set code -1} {$code<=5} {incr code} {
    lappend res [catch {interp invokehidden a retcode $code} msg] $msg
}
puts $res
# an alias into an idle child completes a return there
interp create idle
interp alias {} foo idle return
interp alias {} foo2 idle return -code break x
puts [list [catch foo m] $m [catch foo2 m] $m]
interp eval idle {proc rc {c} {return -code $c r$c}}
interp alias {} rc idle rc
puts [list [catch {rc 2} m] $m [catch {rc 3} m] $m]
interp alias {} foo2 idle return -code break x
catch foo2 m o; puts [dict get $o -errorcode]; puts [dict get $o -errorinfo]
interp alias {} foo3 idle continue
catch foo3 m o; puts [dict get $o -errorcode]; puts [dict get $o -errorinfo]
