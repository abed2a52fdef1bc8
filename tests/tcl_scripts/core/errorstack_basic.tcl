# info errorstack and -errorstack: the CALL/UP entries after INNER (tclsh's
# INNER names a bytecode instruction, so only its presence is printed)
proc show {stack} {
    puts "[lindex $stack 0] [lrange $stack 2 end]"
}
proc f x {g $x$x}
proc g x {error G:$x}
catch {f 12}
show [info errorstack]
proc h {} {uplevel 1 {f 3}}
catch h
show [info errorstack]
catch {f 12} m o
show [dict get $o -errorstack]
proc k2 {} {lindex [list a b] [f 4]}
catch k2 m o
show [dict get $o -errorstack]
catch {apply {x {error $x}} 5}
show [info errorstack]
namespace eval ns {proc p {} {::g 7}}
catch ns::p
show [info errorstack]
proc r {} {return -code error -errorstack {A B} msg}
catch r m o
puts [dict get $o -errorstack]
proc t {} {catch {g 1}; return [info errorstack]}
show [t]
proc deep n {if {$n} {deep [incr n -1]} else {error bottom}}
catch {deep 3}
show [info errorstack]
catch {return -code error -errorstack [list CALL a CALL b] yo} m o
puts [info errorstack]
foreach script {
    {return -code error -errorstack {{}a} eek}
    {return -code error -errorstack a eek}
    {return -code error -errorcode {{}a} eek}
    {info errorstack a b}
} {
    puts "[catch $script m o] $m [dict get $o -errorcode]"
}
