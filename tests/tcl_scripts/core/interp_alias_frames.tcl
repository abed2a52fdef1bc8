# aliases run the target at its current level (info level, uplevel, set of a local)
proc lvl {args} {return "[info level]:[uplevel 1 {namespace current}]:$args"}
interp create a
interp alias a lvl {} lvl x
puts [a eval lvl y]
puts [a eval {proc p {} {lvl z}; p}]
proc outer {} {a eval lvl w}
puts [outer]
proc sv {} {set ::gotit [info level]; uplevel #0 {set ::vv 1}; return ok}
interp alias a sv {} sv
puts [a eval {namespace eval foo {sv}}]:$::gotit:$::vv
interp alias a sref {} set
puts [a eval {sref ::zz 5}]:$::zz
proc inner {} {set local 1; a eval {sref local}}
puts [catch inner m]:$m
interp alias {} self {} lvl me
proc callself {} {self}
puts [callself]
puts [a eval {info level}]
puts [a eval {set x [info level]}]
puts [a eval {proc q {} {info level}; q}]
