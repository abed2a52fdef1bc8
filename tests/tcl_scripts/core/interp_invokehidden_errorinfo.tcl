# a hidden command's error is logged as the child's command (while executing ...)
interp create child
child hide coroutine
catch {child invokehidden coroutine} m o
puts [dict get $o -errorinfo]
child eval {proc p {} {error inp}}
child hide p
catch {child invokehidden p} m o
puts [dict get $o -errorinfo]
child hide set
catch {child invokehidden set a b c} m o
puts [dict get $o -errorinfo]
catch {child invokehidden -global set a b c} m o
puts [dict get $o -errorinfo]
proc perr {} {error boo}
interp alias child f {} perr
catch {child eval f} m o
puts [dict get $o -errorinfo]
interp alias child g {} set a b c
catch {child eval g} m o
puts [dict get $o -errorinfo]
