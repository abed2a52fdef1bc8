# lsort/lsearch option errors: messages and error codes (TCL ARGUMENT MISSING) as tclsh (issue 18)
foreach s {
 {lsort -foo {a b}} {lsort -index} {lsort -index x {a b}} {lsort -stride 0 {a b}} {lsort -stride 3 {a b}} {lsort -stride 2 -index 2 {a b c d}}
 {lsort -command} {lsort -integer {a b}} {lsort -real {1 x}} {lsort} {lsort -decreasing} {lsort -ind 0 {{a} {b}}} {lsort -index end+1 {{a} {b}}}
 {lsort -index 1 {{a} {b}}} {lsort -unique -increasing -dictionary {b a B A 10 9}} {lsort -nocase {b A a B}} {lsort -command foo {b a}}
 {lsearch -foo a b} {lsearch} {lsearch a} {lsearch -index a b} {lsearch -start} {lsearch -start x {a b} a} {lsearch -start 5 {a b} a}
 {lsearch -integer {a b} x} {lsearch -sorted -integer {1 x 3} 3} {lsearch -exact -regexp a b} {lsearch -regexp {a b} (} {lsearch -stride 0 {a b} a}
 {lsearch -stride 2 {a b c} a} {lsearch -index 1 {{a b} {c}} b} {lsearch -all -inline -not {a b a} a} {lsearch -bisect -integer {1 3 5} 4}
 {lsearch -subindices {a b} a} {lsearch -subindices -index 0 {{a b}} a} {lsearch -nocase -exact {A b} a} {lsearch -real {1.0 2} 2}
 {lsearch -s {a b} a} {lsearch -in 0 {{a}} a} {lsort -s 2 {a b}} {lsort -i 0 {{a}}} {lsearch -e {a} a} {lsort -in {a b}}
} { catch $s m; puts "$s -> $m | $::errorCode" }
foreach s {{lsort -command {a b}} {lsort -stride {a b}} {lsort -index {a b}} {lsearch -index {a} b} {lsearch -start {a} b} {lsearch -stride {a} b} {lsearch -index a b} {lsearch -start a b} {lsearch -stride a b}} {set o {}; catch $s m o; puts "$s: $m | [expr {[dict exists $o -errorcode] ? [dict get $o -errorcode] : {-}}]"}
