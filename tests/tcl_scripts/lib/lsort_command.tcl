proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

proc bylen {a b} { expr {[string length $a] - [string length $b]} }
t lsort -command bylen {ccc a bb dddd e}
t lsort -command bylen -decreasing {ccc a bb dddd e}
proc trace_cmp {a b} { puts "cmp $a $b"; string compare $a $b }
t lsort -command trace_cmp {d b c a}
proc bad {a b} { return notanumber }
t lsort -command bad {a b}
proc err {a b} { error "cmp failed" }
t lsort -command err {a b}
t lsort -command {string compare} {b c a}
t lsort -command
