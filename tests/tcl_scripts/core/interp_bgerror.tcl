# background errors of after scripts: bgerror proc, interp bgerror handlers, the default report
after 0 {error "bg failure" "custom info" {BG CODE}}
after 0 {puts "second ran"}
update
puts "after update"
proc bgerror {msg} {puts "bgerror proc: $msg $::errorCode"}
after 0 {error two}
update
rename bgerror {}
proc handler {msg opts} {puts "handler: $msg [dict get $opts -errorcode] [dict get $opts -code]"}
interp bgerror {} handler
after 0 {error three}
update
interp bgerror {} {handler2 extra}
proc handler2 {x msg opts} {puts "h2: $x $msg [dict get $opts -errorinfo]"}
after 0 {error four}
update
puts [interp bgerror {}]
puts end
