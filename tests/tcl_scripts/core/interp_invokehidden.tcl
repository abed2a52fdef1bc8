# interp invokehidden -namespace (made if missing) and -global: the frame and level tclsh gives
interp create a
a eval {proc where {} {return [namespace current]:[info level]}}
a hide where
puts [catch {a invokehidden -namespace nosuch where} m o]:$m:$o
puts [a invokehidden -namespace :: where]
a eval {namespace eval ns {}}
puts [a invokehidden -namespace ns where]
puts [a invokehidden -namespace ::ns where]
puts [a invokehidden -global where]
puts [catch {a invokehidden -namespace ns -global where} m]:$m
puts [catch {a invokehidden -namespace} m]:$m
