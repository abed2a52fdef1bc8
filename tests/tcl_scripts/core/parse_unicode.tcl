# Locale independent: tclsh writes stdout in the system encoding (iso8859-1 under LANG=C).
fconfigure stdout -encoding utf-8
set s "héllo wörld"
puts $s
puts [string length $s]
set ü 5
puts ${ü}
