# -errorstack L given to return: the error stack starts from L, and the procs the
# error then leaves still add their CALLs (a level-0 return's own proc too, a
# level-1 return's not); an uplevel that stays at its level adds no UP
proc r {args} {return -code error -errorstack {CALL a CALL b} yo}
proc r0 {args} {return -level 0 -code error -errorstack {CALL a0} yo}
proc r2 {args} {return -level 2 -code error -errorstack {CALL a2} yo}
proc p {x} {r $x}
proc p0 {x} {r0 $x}
proc p2 {x} {r2 $x}
proc q {x} {p $x}
proc g {x} {error G$x}
foreach c {r p q r0 p0 r2 p2 {uplevel #0 p} {uplevel 0 p} {uplevel #0 g}} {
  catch [list {*}$c 1] m o; puts "$c: [lrange [dict get $o -errorstack] 2 end]"
  proc w {} "catch {$c 1} m o; return \[dict get \$o -errorstack\]"
  puts "  w: [lrange [w] 2 end]"
  proc w2 {} "catch {$c 1} m o; return -options \$o \$m"
  catch w2 m o; puts "  w2: [lrange [dict get $o -errorstack] 2 end] | [lrange [info errorstack] 2 end]"
}
# an error given -errorinfo is already logged: the frame it starts in adds no CALL
proc v1 {} {return -code error -errorinfo given -errorstack {CALL z} e1}
proc v2 {} {v1}
proc v3 {} {v2}
proc v0 {} {return -level 0 -code error -errorinfo given -errorstack {CALL z0} e0}
proc v4 {} {v0}
proc v5 {} {return -code error -errorinfo given e5}
proc v6 {} {v5}
foreach c {v1 v2 v3 v0 v4 v5 v6} {
  catch $c m o; puts "$c: [lrange [dict get $o -errorstack] 2 end] | [dict get $o -errorinfo]"
}
