proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set path [file join [pwd] tmp_trans.txt]
set f [open $path w]
fconfigure $f -translation binary
puts -nonewline $f "a\r\nb\rc\nd"
close $f
foreach mode {auto lf cr crlf binary} {
  set f [open $path]
  fconfigure $f -translation $mode
  set lines {}
  while {[gets $f l] >= 0} { lappend lines $l }
  close $f
  puts "$mode: [llength $lines] [list $lines]"
}
set f [open $path w]
fconfigure $f -translation crlf
puts $f "x"
puts $f "y"
close $f
puts [file size $path]
set f [open $path]
fconfigure $f -translation binary
puts [string map {\r <CR> \n <LF>} [read $f]]
close $f
set f [open $path w]
fconfigure $f -encoding utf-8
puts -nonewline $f "\u00e9"
close $f
puts [file size $path]
set f [open $path]
fconfigure $f -encoding iso8859-1
puts [string length [read $f]]
close $f
file delete $path
