# chan pipe: the two ends as channels, their options, EOF when the write end closes, exec
# redirections to and from them, errors (a broken pipe's EPIPE)
lassign [chan pipe] r w
puts [llength [list $r $w]]
puts [fconfigure $r -blocking]:[fconfigure $w -buffering]:[fconfigure $r -translation]:[fconfigure $w -translation]
puts $w hello
flush $w
puts [gets $r]
puts -nonewline $w "a\nb"
close $w
puts [read $r]:[eof $r]
close $r
puts [catch {chan pipe x} e]$e
lassign [chan pipe] r w
puts $w [string repeat x 10]
close $w
puts [string length [read $r]]
puts [catch {puts $r x} e]$e
puts [catch {gets $w} e]
close $r
lassign [chan pipe] r w
exec echo from-exec >@ $w
close $w
puts [gets $r]
close $r
lassign [chan pipe] r w
fconfigure $w -translation binary
puts -nonewline $w "\u00e9\r\n"
close $w
fconfigure $r -translation binary
puts [binary encode hex [read $r]]
close $r
lassign [chan pipe] r w
puts [fconfigure $r]
puts [fconfigure $w]
puts [tell $r]:[catch {seek $r 0} e]$e
puts $w "line1\nline2"
close $w
puts [exec cat <@ $r]
close $r
lassign [chan pipe] r w
puts [lsort [chan names file*]]
close $r
puts [catch {puts $w x; flush $w} e]:[string range $e 0 40]:[lrange $::errorCode 0 1]
catch {close $w}
