# ::errorInfo cuts a failing command at 150 bytes of Tcl's UTF-8, where NUL is two
# bytes (C0 80) and a character is never split (issue 18)
proc show {script} {
    catch {uplevel #0 $script}
    puts [string length $::errorInfo]
    puts [lindex [split $::errorInfo \n] end]
}
set pad [string repeat x 140]
show "nosuch\0 $pad abcdefgh"
show "nosuch\0\0\0 $pad abcdefgh"
show "nosuch $pad\u00e9\u00e9\u00e9\u00e9\u00e9 tail"
show "nosuch x$pad\u20ac\u20ac\u20ac\u20ac tail"
show "nosuch xx$pad\u20ac\u20ac\u20ac\u20ac tail"
show "nosuch [string repeat \u00e9 80]"
show "nosuch [string repeat \0 80]"
