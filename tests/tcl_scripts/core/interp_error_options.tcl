# An error leaving a child interpreter (interp eval, an alias to a child's
# command, a child's alias to its parent) reaches the caller as a return of
# the child's options (TclTransferResult): they keep the child's order, then
# -code and -level; the error stack goes on from the child's; the trace says
# "invoked from within".  A return -code error completed by interp eval was
# logged nowhere: the child's error stack as it was.  INNER entries name
# bytecode in tclsh, commands here: printed as "-".
proc st {l} {
  set out {}
  foreach {k v} $l { lappend out $k [expr {$k eq "INNER" ? "-" : $v}] }
  return $out
}
proc show {o} {
  set out {}
  dict for {k v} $o {
    if {$k eq "-errorstack"} { set v [st $v] }
    lappend out $k $v
  }
  return $out
}
interp create a
a eval {proc p {} {error inner}}
foreach s {{error foo bar} {error foo} {set nosuch} p {return -code error -errorcode X -foo 1 m}
    {error foo bar baz} {throw {A B} msg} {return -code error m} {set x 1; return -code error -errorinfo i m}} {
  catch {interp eval a $s} m o; puts "$s => [show $o]"
  catch {a eval $s} m o; puts "  [dict keys $o]"
  proc w {} [list a eval $s]; proc w2 {} w
  catch w2 m o; puts "  w2: [st [dict get $o -errorstack]] | [dict get $o -errorline]"
}
interp alias {} al a error
catch {al foo bar} m o; puts "alias: [show $o]"
proc up {args} { error up-$args }
interp alias a up {} up
a eval {proc q {} { catch {up 1} m o; return $o }}
puts "child's alias: [show [a eval q]]"
catch {a eval {up 2}} m o; puts "child's alias, out: [show $o]"
interp delete a
