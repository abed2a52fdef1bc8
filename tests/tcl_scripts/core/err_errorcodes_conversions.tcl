set cases [list {incr x a} {set y 1.5; incr y} {lindex {a b} q} {expr {double("q")}} {if q {}} {expr {"q" && 1}} "llength \"a \{b\"" {dict get {a} b} {expr {1 + "q"}} {expr {sqrt(-1)}} {expr {1 << -1}} {upvar a b} {expr {1/0}} {expr {0x}}]
foreach s $cases {
  catch $s m
  puts "$s -> $m -> $::errorCode"
}
