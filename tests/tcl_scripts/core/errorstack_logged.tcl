# An error made already logged -- `error` or a level-0 `return -code error`
# given a non-empty -errorinfo (Tcl's ERR_ALREADY_LOGGED) -- logs nothing in
# the frame it is raised in: caught there, its -errorstack is the one given
# or, none given, the interpreter's last stack as it was; the next frame that
# logs it starts afresh.  The INNER entries name bytecode in tclsh, commands
# here: printed as "-".
proc st {l} {
  set out {}
  foreach {k v} $l { lappend out $k [expr {$k eq "INNER" ? "-" : $v}] }
  return $out
}
proc dictSort d {
  set r {}
  foreach k [lsort [dict keys $d]] { dict set r $k [dict get $d $k] }
  return $r
}
proc es {script} {
  catch {uplevel 1 $script} m o
  return "[st [dict get $o -errorstack]] | [st [info errorstack]]"
}
puts "es: [es {error foo bar}]"
catch {set nosuch}
catch {error foo bar} m o; puts "stale top: [st [dict get $o -errorstack]]"
proc p1 {} { catch {error foo bar} m o; st [dict get $o -errorstack] }
puts "p1: [p1]"
proc p3 {} { catch {set nosuch}; catch {error foo bar} m o; st [dict get $o -errorstack] }
puts "p3: [p3]"
proc e1 {} { error foo bar }
proc e2 {} { e1 }
proc e3 {} { catch e2 m o; st [dict get $o -errorstack] }
proc e4 {} { catch e1 m o; st [dict get $o -errorstack] }
catch e2 m o; puts "e2: [st [dict get $o -errorstack]]"
puts "e3: [e3]"
puts "e4: [e4]"
proc t1 {} { try { error foo bar } on error {m o} { st [dict get $o -errorstack] } }
puts "t1: [t1]"
# an empty -errorinfo is not a logged one
proc ee {} { error foo {} }
proc ee2 {} ee
catch ee2 m o; puts "ee2: [st [dict get $o -errorstack]]"
proc ee3 {} { catch {error foo {}} m o; st [dict get $o -errorstack] }
puts "ee3: [ee3]"
# catch's options given back to return -options: the same options again
proc rt {} { catch {error foo} m o; return -options $o $m }
proc rt2 {} { rt }
catch rt2 m o; puts "rt2: [st [dict get $o -errorstack]]"
proc rt5 {} {
  catch {error foo} m o; catch {return -options $o $m} m2 o2
  list [st [dict get $o2 -errorstack]] [expr {[dictSort $o] eq [dictSort $o2]}]
}
puts "rt5: [rt5]"
proc rt6 {} {
  catch {error foo} m o; dict set o -errorinfo {}; catch {return -options $o $m} m2 o2
  st [dict get $o2 -errorstack]
}
puts "rt6: [rt6]"
# given stacks, with and without -errorinfo, level 0 and 1, through procs and uplevel
proc g0 {} { return -code error -errorstack {A B} x }
proc g0i {} { return -code error -errorstack {A B} -errorinfo inf x }
proc g1 {} { return -level 1 -code error -errorstack {A B} x }
proc g1i {} { return -level 1 -code error -errorstack {A B} -errorinfo inf x }
proc g2 {} { return -level 2 -code error -errorstack {A B} -errorinfo inf x }
foreach g {g0 g0i g1 g1i g2} {
  catch $g m o; puts "$g: [st [dict get $o -errorstack]]"
  proc w {} $g; proc w2 {} w
  catch w2 m o; puts "  w2: [st [dict get $o -errorstack]]"
  proc wc {} "catch $g m o; st \[dict get \$o -errorstack\]"; puts "  wc: [wc]"
  proc wu {} "uplevel 1 $g"; proc ww {} wu
  catch ww m o; puts "  wu: [st [dict get $o -errorstack]]"
  proc wu0 {} "uplevel 0 $g"; proc ww {} wu0
  catch ww m o; puts "  wu0: [st [dict get $o -errorstack]]"
  puts "  es: [es $g]"
}
# cmdMZ-return-3.*: a caught outcome given back to return -options is caught the same
foreach script {set {set a 1} {error foo} {error foo bar} {error foo bar baz}
    {return -level 0 -code error foo} {return -code error -errorinfo foo -errorcode bar -errorline 10 x}} {
  proc run {s} { uplevel 1 $s }
  run {
    set one [list [catch $script foo bar] $foo [dictSort $bar] $::errorCode $::errorInfo]
    set two [list [catch {return -options $bar $foo} foo2 bar2] $foo2 [dictSort $bar2] $::errorCode $::errorInfo]
    if {[dict exists $bar -errorstack]} {
      puts "[string equal $one $two] [st [dict get $bar -errorstack]] [st [dict get $bar2 -errorstack]]"
    } else { puts "[string equal $one $two] $one" }
  }
}
# a body evaluated as a unit of its own (not compiled into its caller) ends
# the unlogged frame: the command that ran it logs the error afresh
proc n2 {} { set s {error foo bar}; catch $s m o; st [dict get $o -errorstack] }
proc n3 {} { catch {eval {error foo bar}} m o; st [dict get $o -errorstack] }
proc n4 {} { set s {error foo bar}; catch {if 1 $s} m o; st [dict get $o -errorstack] }
proc n5 {} { catch {if 1 {error foo bar}} m o; st [dict get $o -errorstack] }
proc n6 {} { catch {uplevel 0 {error foo bar}} m o; st [dict get $o -errorstack] }
proc n7 {} { catch {apply {{} {error foo bar}}} m o; st [dict get $o -errorstack] }
proc n8 {} { catch {foreach x 1 {error foo bar}} m o; st [dict get $o -errorstack] }
proc n9 {} { catch {namespace eval ::nsx {error foo bar}} m o; st [dict get $o -errorstack] }
foreach n {n2 n3 n4 n5 n6 n7 n8 n9} { puts "$n: [$n]" }
