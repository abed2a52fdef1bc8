# format reads its format string as a C string: a NUL inside a field
# specifier ends it ("format string ended in middle of field specifier");
# a NUL in the literal text is copied (TclAppendFormatToObj)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
foreach spec [list "%\0d" "%5\0d" "%\0" "a%-\0s" "%l\0d" "%ll\0d" "%1\$\0d" "%.\0f" \
                  "%5.2\0f" "%h\0d" "%#\0x" "%*\0d" "%" "%5" "%q" "%\u00e9"] {
  t format $spec 1 2
  catch {format $spec 1 2} m o
  puts [dict get $o -errorcode]
}
puts [string length [format "a\0%d\0b" 7]]
t scan 12 "%\0d"
t scan 12 "%5\0d"
t scan 12 "%l\0d"
