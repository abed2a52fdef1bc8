# An expression syntax error quotes the expression in bytes of Tcl's UTF-8
# (NUL is C0 80 there, a lone surrogate from invalid bytes 3 bytes), and each
# quoted piece keeps only whole characters (AppendPrintfToObjVA)
# (the output shows each non-ASCII character as \uXXXX: a lone surrogate
# written out raw is 3 invalid bytes, which the fuzzer's comparison counts apart)
proc ascii {s} { join [lmap c [split $s ""] {expr {[scan $c %c] < 128 ? $c : [format \\u%04X [scan $c %c]]}}] "" }
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts [ascii "[list $args] -> <$r>"] }
foreach ch [list \u00e9 \u20ac \U1F600 \0 "a\0" [encoding convertfrom utf-8 [binary format H* eda080]]] {
  for {set k 0} {$k < 4} {incr k} {
    set pad [string repeat x $k]
    t expr "$pad[string repeat $ch 30] + 1 2 [string repeat $ch 30]"
    t expr "1 ++ [string repeat $ch 30] 2 ("
    catch {expr "$pad[string repeat $ch 25] +* 2"}
    puts [ascii $::errorInfo]
  }
}
t expr {1 +* ÿ‏}
t expr {1 + ְ€ 2}
t expr "1 + ם € 2"
t expr {יייייייייייייייייייייייייייייי + 1 2}
