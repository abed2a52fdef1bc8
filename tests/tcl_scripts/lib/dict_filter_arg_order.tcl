# dict filter checks in Tcl's order: the filter type, then the script form's words
# and variable names, then the dictionary (DictFilterCmd)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r | $::errorCode"}; puts "[list $args] -> <$r>" }
foreach d {{a 1 b 2} {a 1 b} "a \{1" {}} {
  t dict filter $d bogus
  t dict filter $d scr {k v} {expr 1}
  t dict filter $d script {k v}
  t dict filter $d script k {expr 1}
  t dict filter $d script {k v w} {expr 1}
  t dict filter $d script {k v} {expr 1} extra
  t dict filter $d script {k v} {string match a* $k}
  t dict filter $d key
  t dict filter $d key a*
  t dict filter $d value 2
  t dict filter $d v 1 2
  t dict for {k v} $d {}
  t dict for k $d {}
  t dict filter $d
}
proc p {d} { dict filter $d script {k v} {expr {$v > 1}} }
t p {a 1 b 2}
t p {a 1 b}
