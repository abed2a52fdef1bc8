# return option errors: messages and codes as tclsh (issue 18)
foreach s {
 {return -code rror -errorstack {}a x} {return -errorstack {}a -code rror x} {return -level x -code rror x} {return -code rror -level x x}
 {return -options {-code error -e} x} {return -options x y} {return -options {a} y} {return -errorcode {}a x} {return -errorinfo x -code bad y}
 {return -level -1 x} {return -code error -errorstack {a} x} {return -errorstack {}a -level -1 x}
} { set o {}; catch $s m o; puts "$s -> $m | [expr {[dict exists $o -errorcode] ? [dict get $o -errorcode] : {-}}]" }
foreach s [list [list return -code rror -errorstack "{}a" x] [list return -errorstack "{}a" -code rror x] [list return -level -1 -errorstack "{}a" x] [list return -errorcode "{}a" -level x y] [list return -errorcode "{}a" -errorstack "{}b" y] [list return -errorstack "{}a" -errorcode "{}b" y] [list return -code bad -level -2 z] [list return -level -2 -code bad z]] {
  set o {}; catch $s m o; puts "$s -> $m | [expr {[dict exists $o -errorcode] ? [dict get $o -errorcode] : {-}}]"
}
# -options alone with a result is Tcl's runtime form ('expected dict'); every other form 'bad -options value'
foreach s {{return -options foo} {return -options {a b c}} {return -options {a b c} z} {return -code error -options foo} {return -options foo -code error x}} {
  catch $s m o; puts "$s -> $m | [dict get $o -errorcode]"
}
proc p {} {return -options foo}; catch p m; puts $m
