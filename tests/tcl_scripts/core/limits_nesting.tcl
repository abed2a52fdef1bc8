# nesting limits give Tcl's own errors, not a crash (issue 18)
proc f n {f [expr {$n+1}]}
puts [list [catch {f 0} m] $m $::errorCode]
proc g n {uplevel 1 [list g [expr {$n+1}]]}
puts [list [catch {g 0} m] $m]
proc h n {catch {h [expr {$n+1}]} m; error $m}
puts [list [catch {h 0} m] $m]
proc e n {eval [list e [expr {$n+1}]]}
puts [list [catch {e 0} m] $m]
proc x n {expr {[x [expr {$n+1}]]}}
puts [list [catch {x 0} m] $m]
proc s n {subst {[s [expr {$n+1}]]}}
puts [list [catch {s 0} m] $m]
proc d n {expr {$n < 990 ? [d [expr {$n+1}]] : $n}}
puts [d 0]
foreach n {1300 2000} {
  set s "set x [string repeat {[list } $n]1[string repeat {]} $n]"
  puts [list $n [catch $s m] $m $::errorCode]
  set s "set x [string repeat {[} $n]list 1[string repeat {]} $n]"
  puts [list $n [catch $s m] $m $::errorCode]
}
set s "expr {[string repeat {[expr } 1500]1[string repeat {]} 1500]}"
puts [list [catch $s m] $m]
puts [list [catch {expr [string repeat {[} 3000]expr 1[string repeat {]} 3000]} m] $m]
