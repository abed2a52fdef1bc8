proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set path [file join [pwd] tmp_fconf.txt]
set f [open $path w]
t fconfigure $f
t fconfigure $f -buffering
t fconfigure $f -buffering line
t fconfigure $f -buffering
t fconfigure $f -buffering bad
t fconfigure $f -translation crlf
t fconfigure $f -translation
t fconfigure $f -encoding
t fconfigure $f -encoding iso8859-1
t fconfigure $f -encoding
t fconfigure $f -encoding nosuch
t fconfigure $f -blocking
t fconfigure $f -bogus
t fconfigure $f -translation bad
t fconfigure $f -buffersize
puts $f "a\nb"
close $f
set f [open $path rb]
t read $f
close $f
set f [open $path]
t fconfigure $f -translation
t read $f
close $f
set f [open $path r+]
t fconfigure $f -translation
t fconfigure $f -eofchar
close $f
t fconfigure stdout -buffering
t fconfigure stderr -buffering
t fconfigure stdin -translation
file delete $path
