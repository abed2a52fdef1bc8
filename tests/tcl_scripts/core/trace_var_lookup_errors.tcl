# trace on a variable name that cannot hold one: adding fails with TclObjLookupVar's
# errorCode (the first part of the name in it); looking for or removing one does not fail
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r | $::errorCode"}; puts "[list $args] -> <$r>" }
set sc 1
array set ar {a 1}
t trace add variable ::nosuch::x write puts
t trace add variable nosuch::x write puts
t trace add variable sc(1) write puts
t trace variable sc(1) w puts
t trace add variable ar(a)(b) write puts
t trace remove variable ::nosuch::x write puts
t trace info variable ::nosuch::x
t trace remove variable sc(1) write puts
t trace vinfo ::nosuch::x
proc p {} { upvar #0 ar(a) e; trace add variable e(1) write puts }
t p
