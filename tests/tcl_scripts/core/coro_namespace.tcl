# a coroutine runs at level #0 in ::, its command resolved in the creating namespace (my in a method)
namespace eval ns { proc gen {} { yield 1; error boom } }
namespace eval ns { puts [coroutine c gen] }
puts [lsort [info commands ::ns::c*]]
catch {ns::c} m o; puts $m; puts [dict get $o -errorinfo]
oo::class create G { method run {} { yield a; yield b } ; method start {} { coroutine [self namespace]::co my run } }
G create g
puts [g start]
puts [[info object namespace g]::co]
namespace eval ns2 { proc gen {} { yield 1; break } }
namespace eval ns2 { puts [coroutine c gen] }
puts [catch {ns2::c} m]:$m
