# info commands lists what resolves through the namespace path, then the global namespace
proc foo0 {} {}
namespace eval ::test_ns_1 {}
namespace eval ::test_ns_2 {}
proc ::test_ns_1::foo1 {} {}
proc ::test_ns_2::foo2 {} {}
namespace eval ::test_ns_3 {
    variable result {}
    lappend result [info commands foo*]
    namespace path {::test_ns_1 ::test_ns_2}
    lappend result [info commands foo*]
    proc foo2 {} {}
    lappend result [info commands foo*]
    rename foo2 {}
    lappend result [info commands foo*]
    namespace delete ::test_ns_1
    lappend result [info commands foo*]
    lappend result [info procs foo*]
    puts $result
}
