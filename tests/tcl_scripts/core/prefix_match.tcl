# tcl::prefix all, longest and match
proc show {script} {
    set r [catch {uplevel 1 $script} m o]
    puts "$script -> $r {$m} [expr {$r == 1 ? [dict get $o -errorcode] : {}}]"
}
show {tcl::prefix match {apa bepa cepa depa} cepa}
show {tcl::prefix match {apa bepa cepa depa} be}
show {tcl::prefix match -exact {apa bepa cepa depa} be}
show {tcl::prefix match -exact {apa bepa} bepa}
show {tcl::prefix match -message wombat {apa bepa bear depa} be}
show {tcl::prefix match {apa apb} ap}
show {tcl::prefix match {apa apb} {}}
show {tcl::prefix match {apa} {}}
show {tcl::prefix match {ap apa} ap}
show {tcl::prefix match {apa apa} ap}
show {tcl::prefix match {} ap}
show {tcl::prefix match -error {} {apa bepa} x}
show {tcl::prefix match -error {-errorcode MY} {apa bepa} x}
show {tcl::prefix match -error x {apa} x}
show {tcl::prefix match -error "{}x" {apa} x}
show {tcl::prefix match -error {-code 3} {apa} x}
show {tcl::prefix match -error str1 str2}
show {tcl::prefix match -message str1 str2}
show {tcl::prefix match a b c}
show {tcl::prefix match -ex -exact {a b} a}
show {tcl::prefix match a}
proc opt {args} {
    set o [dict create -a x -b y]
    foreach {k v} $args {dict set o [tcl::prefix match -error {-level 1} {-a -b -c} $k] $v}
    return $o
}
show {opt -a 1 -c 2}
show {opt -x 1}
puts [catch {opt -x 1} m o]|$m|[dict get $o -errorinfo]
show {tcl::prefix all {apa aska appa} a}
show {tcl::prefix all {apa aska appa} ap}
show {tcl::prefix all {apa aska appa} p}
show {tcl::prefix all {apa aska appa} {}}
show {tcl::prefix all {a b a} a}
show {tcl::prefix all a}
show {tcl::prefix all "{}x" a}
show {tcl::prefix longest {apa aska appa} a}
show {tcl::prefix longest {apa bska appa} a}
show {tcl::prefix longest {apa bepa} c}
show {tcl::prefix longest {apa {} appa} {}}
show {tcl::prefix longest "ax\u00e9 bep ax\u00e8" a}
show {tcl::prefix longest a b c}
show {tcl::prefix l {abc abd} a}
show {tcl::prefix bogus}
show {tcl::prefix}
show {lsort [info commands ::tcl::prefix::*]}
# the empty word abbreviates every choice of a command's options too
show {string is {} x}
show {lsort {} {a b}}
show {namespace ensemble {}}
show {string {}}
