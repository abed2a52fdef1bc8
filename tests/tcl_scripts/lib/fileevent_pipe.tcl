# fileevent and chan event on the ends of a chan pipe, run by vwait and update: lines as
# they come, end of file, a handler's error as a background error, removing handlers
lassign [chan pipe] r w
puts [fileevent $r readable]
puts [catch {fileevent $w readable x} e]$e
puts [catch {fileevent $r writable x} e]$e
puts [catch {fileevent $r foo x} e]$e
puts [catch {fileevent $r} e]$e
puts [catch {fileevent nosuch readable} e]$e
puts [catch {chan event $r} e]$e
fileevent $r readable [list got $r]
puts [fileevent $r readable]
proc got {c} {
    if {[gets $c line] < 0} {
        if {[eof $c]} { puts eof; close $c; set ::done 1 }
        return
    }
    puts "line: $line"
    if {$line eq "bad"} { error "handler failed on $line" }
}
proc bgerror {msg} { puts "bgerror: $msg, handler now {[fileevent $::r readable]}"; fileevent $::r readable [list got $::r] }
puts $w "one"; flush $w
after 50 [list puts $w two]
after 60 [list flush $w]
after 70 [list puts $w bad]
after 80 [list flush $w]
after 100 [list close $w]
vwait done
# writable: a pipe with room is writable at once; the handler removes itself
lassign [chan pipe] r w
chan event $w writable [list apply {{w} { puts "writable [chan event $w writable]"; puts $w data; chan event $w writable {}; flush $w }} $w]
update
puts [chan event $w writable]:[gets $r]
close $w
close $r
# a channel closed with its handler set: the handler goes with it
lassign [chan pipe] r w
fileevent $r readable {puts never}
close $r
close $w
update
