# string toupper/tolower/totitle map each character to one, by UnicodeData's
# simple mappings as Tcl_UniCharToUpper/Lower/Title do: U+0130 lowers to i, the
# Greek letters with ypogegrammeni upper to their titlecase letter, and a
# letter whose only mapping is several characters (sharp s) stays
foreach c [list \u0130 \u1f80 \u1f88 \u1f97 \u1fa5 \u1fb3 \u1fbc \u1fc3 \u1ff3 \u00df \u0149 \u1fb2 \u1fb6 \u01c5 \u01c4 \u01c6 \ufb00 \u0587 \u1e96] {
  puts "[scan $c %c]: [scan [string toupper $c] %c] [scan [string tolower $c] %c] [scan [string totitle $c] %c]"
}
puts [string equal -nocase \u0130 i]
puts [string compare -nocase \u0130x ix]
puts [string tolower "A\u0130B"]
