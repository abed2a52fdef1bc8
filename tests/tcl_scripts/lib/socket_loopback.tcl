# socket: a loopback server and its clients in one script, driven by fileevent and vwait
# (channel names and ports vary from run to run and are not printed)
set s [socket -server accept -myaddr 127.0.0.1 0]
lassign [fconfigure $s -sockname] addr - port
puts "server on $addr: [string is integer -strict $port] [dict keys [fconfigure $s]]"
set served 0
proc accept {c addr port} {
    puts "accepted from $addr [fconfigure $c -translation] [lindex [fconfigure $c -peername] 0]"
    fconfigure $c -buffering line -blocking 0
    fileevent $c readable [list echo $c]
}
proc echo {c} {
    set n [gets $c line]
    if {$n < 0} {
        if {[eof $c]} { close $c; incr ::served; return }
        puts "server: partial line, blocked [fblocked $c]"
        return
    }
    puts $c "echo: $line ([string length $line])"
}
# one client, line by line, a line written in two pieces
set c [socket 127.0.0.1 $port]
puts "client: [dict keys [fconfigure $c]] [fconfigure $c -buffering] [fconfigure $c -blocking]"
puts "peer port is the server's: [expr {[lindex [fconfigure $c -peername] 2] == $port}]"
fconfigure $c -buffering line
fileevent $c readable [list apply {{c} { lappend ::replies [gets $c] }} $c]
puts $c hello
vwait replies
puts -nonewline $c "part"; flush $c
after 100 [list apply {{c} { puts $c "ial"; flush $c }} $c]
vwait replies
puts [join $replies \n]
close $c
vwait served
# a binary client: bytes, crlf untouched, the whole reply read at end of file
proc sink {c addr port} {
    fconfigure $c -translation binary
    fileevent $c readable [list apply {{c} {
        append ::got [read $c]
        if {[eof $c]} { puts $c "[string length $::got] [binary encode hex $::got]"; close $c }
    }} $c]
}
set s2 [socket -server sink -myaddr 127.0.0.1 0]
set port2 [lindex [fconfigure $s2 -sockname] 2]
set c [socket 127.0.0.1 $port2]
fconfigure $c -translation binary
puts -nonewline $c "a\r\nb\x00\xff"
close $c
after 300 {set ::waited 1}
vwait waited
puts [string length $got]:[binary encode hex $got]
close $s2
# errors
puts [catch {socket} e]$e
puts [catch {socket -server} e]$e
puts [catch {socket -foo x y} e]$e
puts [catch {socket -server x -async 0} e]$e
puts [catch {socket 127.0.0.1} e]$e
puts [catch {fconfigure $s -peername x} e]
puts [catch {socket -server foo -myaddr 999.1.1.1 0} e]$e:$::errorCode
puts [catch {socket -server foo -myaddr 1.2.3.4 0} e]$e:$::errorCode
puts [catch {socket -server foo -myaddr 127.0.0.1 $port} e]$e:$::errorCode
puts [catch {socket 127.0.0.1 99999} e]$e
puts [catch {socket 127.0.0.1 x} e]$e:$::errorCode
close $s
puts [catch {socket 127.0.0.1 $port} e]$e:$::errorCode
