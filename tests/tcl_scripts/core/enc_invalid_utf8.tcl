# Invalid UTF-8 in a script: Tcl 8.6 reads C0 80 as NUL, ED A0 80 as a lone
# surrogate, any other bad byte as itself, and writes them back (issue 18)
set s "aÀ€b"
puts [string length $s]
puts [scan [string index $s 1] %c]
puts $s
set t "xí €yí¿¿z"
puts [string length $t]
puts [format %X [scan [string index $t 1] %c]]
puts $t
set u "ÿÃ â‚A Á¿ ô€€ Ã©"
puts [string length $u]
foreach c [split $u ""] { lappend codes [scan $c %c] }
puts $codes
puts $u
puts [string length [encoding convertfrom utf-8 [binary format H* c080eda080ff]]]
puts [string length [encoding convertto utf-8 $t]]
# a lone CR in a script ends a line, as in a file read with -translation auto
set v "pq"
puts [string length $v] puts [scan [string index $v 1] %c]
puts [info script]
