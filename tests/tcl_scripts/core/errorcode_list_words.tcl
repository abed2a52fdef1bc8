# errorCode words that are names are list elements: {a b}, a\"b (issue 18)
foreach s {
  {set {a b}} {set {a"b(x)}} {unset {a b}} {dict get {a 1} {b c}} {unset -nocomplain q; array set q {}; unset "q(a b)"}
  {uplevel {a b} x} {upvar {#a b} x y} {info level {a b}} {info level x} {info body {a b}} {info default info {a b} x}
  {namespace children {a b}} {expr {[{a b}]}} {encoding convertto {a b} x} {puts {a b} x} {rename {a b} c}
  {trace add command {a b} delete x} {namespace ensemble configure {a b}} {interp eval {a b} x}
  {dict update {a 1} {x y}} {after cancel {a b}} {after info {a b}} {clock format 0 -format {} -gmt 1 -locale C -foo {a b}}
} {
  catch $s m; puts "$s -> $::errorCode"
}
