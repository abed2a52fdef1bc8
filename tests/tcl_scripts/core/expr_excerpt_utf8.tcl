# An expression syntax error quotes the expression in bytes of Tcl's UTF-8
# (NUL is C0 80 there, a lone surrogate from invalid bytes 3 bytes), and each
# quoted piece keeps only whole characters (AppendPrintfToObjVA)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
foreach ch [list \u00e9 \u20ac \U1F600 \0 "a\0" [encoding convertfrom utf-8 [binary format H* eda080]]] {
  for {set k 0} {$k < 4} {incr k} {
    set pad [string repeat x $k]
    t expr "$pad[string repeat $ch 30] + 1 2 [string repeat $ch 30]"
    t expr "1 ++ [string repeat $ch 30] 2 ("
    catch {expr "$pad[string repeat $ch 25] +* 2"}
    puts $::errorInfo
  }
}
t expr {1 +* ÿ‏}
t expr {1 + ְ€ 2}
t expr "1 + ם € 2"
t expr {יייייייייייייייייייייייייייייי + 1 2}
