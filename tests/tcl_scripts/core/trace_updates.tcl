# which traces append, lappend and incr run, compiled (in a proc) and not
proc tr {args} {global log; lappend log $args}
proc run {script} {
    global log
    set log {}
    uplevel #0 $script
    puts $log
}
run {unset -nocomplain v; trace add variable v {read write} tr; append v abc; append v d}
run {set v}
run {unset -nocomplain l; trace add variable l {read write} tr; lappend l a; lappend l b c}
run {unset -nocomplain n; set n 0; trace add variable n {read write} tr; incr n; incr n 5}
run {unset -nocomplain a; trace add variable a {read write} tr; lappend a(k) x; append a(k) y; incr a(i)}
proc inproc {} {
    set s 1
    trace add variable s {read write} tr
    append s 2
    lappend s 3
    incr s 0
    set s
}
run {catch inproc m; puts $m}
# lappend ignores its read traces' errors
run {unset -nocomplain e; trace add variable e read {error nope ;#}; puts [lappend e x]}
# a write trace sees the new value
run {unset -nocomplain w; trace add variable w write {puts "w is [set w] ;#"}; lappend w 1; lappend w 2; append w 3}
