# wrong # args of a proc, lambda or method: each word of the usage quoted as a
# list's first element (Tcl_WrongNumArgs: "#a" is {#a}, "?a b?" {?a b?}); a bad
# formal argument is noted "(creating proc NAME)" after the namespace check
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
proc # {a} {}
t #
proc p {{#} b} {}
t p
proc q {#a {b #} args} {}
t q
proc {a b} {x} {}
t {a b}
proc r {{x#}} {}
t r 1 2
namespace eval ns { proc # {a} {} ; proc {x y} {a} {} }
t ns::#
t {ns::x y}
proc {#x} {{a {#}}} {}
t #x 1 2
proc z {{{a b} 1} {{c d}} {#}} {}
t z
proc z2 {{{#a} 1} x\{ "y\}" {$z} {[w]} \\} {}
t z2
proc z3 {{a "1 2"} {{#b} {}} args} {}
t z3 1 2
t apply {{# {a #}} {}}
t apply {{{a b} x} {}}
oo::class create C { method m {{#} {{a b} 1} {c d}} {} ; method {#n} {{#}} {}; constructor {{#} {a b}} {} }
C create c 1 2
t c m
t c #n
oo::objdefine c method o {{#} x} {}
t c o
t proc nos::b {{}} {}
t proc nos::b {a} {}
foreach spec [list {{}} {{{} }} {{} a} {{a b c}} a::b a(1) "\"a" {{a b} c d} "\{"] {
  catch {proc x $spec {}} m o
  puts "$m | [dict get $o -errorcode]"
  puts $::errorInfo
}
namespace eval ns {}
catch {proc ns::y {{}} {}} m o; puts $::errorInfo
catch {proc nos::y {{}} {}} m o; puts $::errorInfo
catch {apply {{{}} {}}} m o; puts [dict get $o -errorcode]
