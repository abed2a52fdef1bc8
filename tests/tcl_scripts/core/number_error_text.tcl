# 'expected integer/floating-point number/boolean value/number but got "..."'
# from TclParseNumber quotes at most 50 bytes of the value, whole characters
# (TCL VALUE NUMBER); Tcl_GetLongFromObj's own message (incr, dict incr of a
# key the dict has: TCL VALUE INTEGER) quotes it whole
set s [string repeat 1234567890 8]x
set u [string repeat \u00e9 40]x
set v "[string repeat a 49]\u00e9b"
set w "[string repeat a 48]\0\0\0"
foreach val [list $s $u $v $w abc] {
  foreach c {
    {format %d $val} {format %f $val} {expr {abs($val)}} {expr {$val && 1}} {if {$val} {}}
    {expr {double($val)}} {lsort -real [list 1 $val]} {lsort -integer [list 1 $val]} {binary format i $val}
    {expr {max(1,$val)}} {expr {srand($val)}} {string repeat a $val} {info level $val}
    {dict incr nod a $val} {set d {a 1}; dict incr d a $val} {set d [list a $val]; dict incr d a}
    {set y 1; incr y $val} {set y $val; incr y}
  } {
    catch $c m o
    puts "[string length $m] $m | [dict get $o -errorcode]"
  }
}
# Tcl_GetIntFromObj sites quote the whole value (TCL VALUE INTEGER)
foreach val [list $s $u abc 4294967297 18446744073709551616] {
  foreach c {{format %c $val} {format %*d $val 1} {format %.*f $val 1} {lsort -stride $val {a b}}} {
    catch $c m o
    puts "[string length $m] $m | [dict get $o -errorcode]"
  }
}
