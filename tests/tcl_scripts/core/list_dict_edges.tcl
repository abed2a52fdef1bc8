# list and dict commands at their edges (indices, options, errors) against tclsh
proc show {script} { set r [catch {uplevel 1 $script} m]; puts "$script -> $r {$m}" }
foreach c {
 {lrange {a b c d} 1 end-1} {lrange {a b c} -5 1} {lrange {a b c} 2 1} {lrange "a \{" 0 0}
 {linsert {a b c} 1 x y} {linsert {a b c} end x} {linsert {a b c} end-1 x} {linsert {a b c} -5 x} {linsert {a b c} 10 x}
 {lreplace {a b c} 1 1} {lreplace {a b c} 1 0 x} {lreplace {a b c} 5 6 x} {lreplace {} 0 0 x} {lreplace {a b c} end end}
 {lsearch {a b c} b} {lsearch -exact {a b c} d} {lsearch -all {a b a} a} {lsearch -inline -glob {abc abd x} ab*} {lsearch -not {a a b} a}
 {lsearch -integer {1 2 3} 02} {lsearch -sorted {a b c d} c} {lsearch -start 1 {a b a} a} {lsearch -index 1 {{a 1} {b 2}} 2} {lsearch -subindices -index 1 -inline {{a 1} {b 2}} 2}
 {lsearch -regexp {abc bcd} ^b} {lsearch -nocase {A B} b} {lsearch -bisect {1 3 5} 4} {lsearch -real {1.0 2.0} 2} {lsearch -foo a b}
 {lsort {b a c}} {lsort -decreasing {b a c}} {lsort -integer {10 9 100}} {lsort -real {1.5 1e1 -2}} {lsort -dictionary {a10 a9 A1}}
 {lsort -unique {a b a}} {lsort -index 1 {{a 2} {b 1}}} {lsort -stride 2 {b 1 a 2}} {lsort -stride 2 -index 1 {b 2 a 1}} {lsort -nocase {B a C}}
 {lsort -indices {c a b}} {lsort -integer {a 1}} {lsort -command {string compare} {b a}} {lsort -stride 3 {a b}} {lsort -index end {{a b} {c a}}}
 {lindex {a {b c}} 1 0} {lindex {a b} end} {lindex {a b} {}} {lindex {a b} 5} {lindex {{a b}} 0 end}
 {lset l 0 x} {llength {a b {c d}}} {llength "a \{"} {lrepeat 3 a b} {lrepeat 0 a} {lrepeat -1 a}
 {lreverse {a b c}} {lassign {a b c} x y} {join {a b c} ,} {join {}} {split a,b,,c ,} {split abc {}} {split "a b" {}}
 {concat a {b c} { d }} {list a {b c} "d e"} {lmap x {1 2} {incr x}} {lappend nv a b}
 {dict create a 1 b 2} {dict get {a 1} a} {dict get {a 1} b} {dict exists {a {b 1}} a b} {dict keys {a 1 b 2} b*}
 {dict merge {a 1} {b 2 a 3}} {dict remove {a 1 b 2} a} {dict replace {a 1} a 2 c 3} {dict size {a 1 b 2}} {dict values {a 1 b 2}}
 {dict filter {a 1 b 2} key a} {dict filter {a 1 b 2} value 2} {dict info {a 1}} {dict for {k v} {a 1} {}} {dict map {k v} {a 1} {set v}}
 {dict incr nd x} {dict lappend nd2 k a b} {dict append nd3 k ab} {dict set nd4 a b c} {dict unset nd4 a b} {set nd4}
 {dict get {a 1} a b} {dict create a} {dict bogus} {dict with} {dict update nd5 a b {}}
} { show $c }
