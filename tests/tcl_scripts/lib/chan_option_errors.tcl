# channel option and argument errors: messages and errorCodes as tclsh's
# (Tcl_GetInt/Tcl_GetBoolean's codes, -eofchar asked alone, fileevent's index code)
proc t {args} {
  if {[catch {uplevel 1 $args} r]} {set r "ERR $r | $::errorCode"}
  puts [string map [list $::f F $::g G $::path P] "[list $args] -> <$r>"]
}
set g none
set f [file tempfile path]
close $f
set f [open $path w]
t puts $f hello
t puts -nonewline $f
t puts -nonew $f x
t puts $f a b
t puts
t puts nosuch x
t fconfigure $f -bogus
t fconfigure $f -buffering
t fconfigure $f -buffering bad
t fconfigure $f -translation bogus
t fconfigure $f -encoding nosuch
t fconfigure $f -blocking maybe
t fconfigure $f -eofchar
t fconfigure $f -buffersize x
t fconfigure $f -buffersize 10000000000
t seek $f x
t seek $f 0 bogus
t seek $f -1
t tell $f x
t flush nosuch
t close $f
t close $f
t gets $f
t open nosuch_dir/x r
t open $path bogus
t open $path {RDONLY BOGUS}
t open $path r 0x
t open
set g [open $path]
t gets $g
t gets $g v
t gets $g v extra
t read $g -1
t read $g x
t read -nonewline $g 5
t read
t eof
t eof $g x
t fblocked $g
t chan configure $g -translation
t chan bogus
t chan close $g read
t chan close $g write
t chan close $g bogus
t close $g
t file bogus
t file exists
t file size nosuch_file
t file mtime nosuch_file
t file stat nosuch_file a
t file join
t file extension
t file rootname a.b.c
t file split {}
t file tail /a/b/
t file dirname /
t file normalize
t file readlink $path
t file type nosuch
t file attributes nosuch
t file copy
t file mkdir
t file isdirectory
t glob -nocomplain nosuch*
t glob nosuch*
t glob -bogus x
t read stdin x y
t fcopy
t fcopy stdin nosuch
t socket
t eof stdin
t fileevent stdin bogus
t fileevent stdin readable x y
t chan pending bogus stdin
t chan truncate stdin
t flush stdin
set f [open $path w]; puts [list [fconfigure $f -eofchar]]; fconfigure $f -eofchar x; puts [list [fconfigure $f -eofchar]]; close $f
set f [open $path r]; puts [list [fconfigure $f -eofchar]]; fconfigure $f -eofchar x; puts [list [fconfigure $f -eofchar]]; close $f
set f [open $path r+]; puts [list [fconfigure $f -eofchar]]; close $f
puts [list [fconfigure stdout -eofchar]]
puts [list [fconfigure stdin -eofchar]]
set f [open $path w]; puts [fconfigure $f]; close $f
file delete $path
