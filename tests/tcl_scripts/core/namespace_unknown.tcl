# namespace unknown: the handler of commands not found, per namespace
proc show {script} { set r [catch {uplevel 1 $script} m]; puts "$script -> $r {$m}" }
show {namespace unknown}
show {namespace eval foo {namespace unknown}}
proc h args {return "H: $args"}
show {namespace eval foo {namespace unknown h}}
show {namespace eval foo {namespace unknown}}
show {namespace eval foo {nosuch 1 2}}
show {nosuch 3}
show {namespace unknown {h pre}}
show {nosuch 4}
show {namespace eval bar {nosuch 5}}
show {namespace unknown {}}
show {namespace unknown}
show {nosuch 6}
show {namespace eval foo {namespace unknown nohandler}}
show {namespace eval foo {nosuch 7}}
show {namespace unknown a b}
proc p {} { nosuch 8 }
show {namespace eval foo {proc q {} {nosuch 9}}; foo::q}
