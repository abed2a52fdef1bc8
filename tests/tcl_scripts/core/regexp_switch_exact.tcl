# regexp/regsub switches are matched exactly at run time (Tcl_GetIndexFromObj
# with TCL_EXACT); only the compiled shape `regexp ?-nocase? ?--? RE STRING`
# with literal switches takes a prefix of -nocase (TclCompileRegexpCmd).
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t regexp -al a b
t regexp -no a A
t regexp -nocase a A
t regexp -st 1 a abc
t regexp -start
t regexp -start x a b
t regexp -start 1 a
t regexp -start end-1 a abc
t regexp -start -5 a abc
t regexp -start 99999999999999999999 a abc
t regexp -about -start 1 {(a)}
t regexp - a b
t regsub -st c d
t regsub -al a b c
t regsub -no a A b
t regsub -start end+5 a abca X
t regsub -start x a b c
# compiled (a catch body, a proc body): -nocase's prefixes in that shape only
puts [catch {regexp -no a A} m]$m
puts [catch {regexp -n a A} m]$m
puts [catch {regexp -no -- -a -A} m]$m
puts [catch {regexp -no -a -A} m]$m
puts [catch {regexp -no a A x} m]$m
puts [catch {regexp -no -no -- -n} m]$m
puts [catch {regexp -no -al a A} m]$m
puts [catch {regexp -al a A} m]$m
set o -no
puts [catch {regexp $o a A} m]$m
puts [catch {regsub -no a A b} m]$m
proc p {} { list [regexp -noc a A] [catch {regexp -noc a A v} m] $m }
puts [p]
puts [catch {eval regexp -no a A} m]$m
# evaluated command by command (not compiled): the exact rule again
puts [catch {regexp -no a A} m]$m
if {[catch {set x [regexp -no b B]} m]} { puts "ERR $m" } else { puts $x }
# -start's index is checked where it is read, before the arguments are counted
t regsub -start a c d
t regexp -start a c
t regexp -start end+1x
t regsub -start 99999999999999999999 a
t regexp -start 1 -start x a b
