# namespace delete: a namespace a frame is in dies when none is (its contents kept until then); deleting one unsets its own variables (links to it fail), not what it links to; the children are unlinked from it first
namespace eval t1 {
  variable r 5
  set q 6
  namespace delete [namespace current]
  puts [list $r $q [namespace current] [info exists r]]
}
namespace eval test_ns_var {
	variable result
        namespace eval subns {
	    variable foo 2
	}
	upvar 0 subns::foo foo
	lappend result [catch {set foo} msg] $msg
        namespace delete subns
	lappend result [catch {set foo 3} msg] $msg
	lappend result [catch {set foo(3) 3} msg] $msg
        namespace delete [namespace current]
	puts $result
}
namespace eval test_ns_0 { variable x test_ns_0 }
namespace eval test_ns_1 { namespace upvar ::test_ns_0 x w; puts [set w] }
namespace delete test_ns_1
puts [set ::test_ns_0::x]
namespace eval test_ns_1 { proc a {} { namespace upvar ::test_ns_0 x w; set w }; puts [a] }
namespace eval a { variable foo 2; variable arr; array set arr {1 2} }
proc p {} {
  upvar 0 a::foo foo a::arr arr
  namespace delete a
  lappend r [catch {set foo} m] $m [catch {set foo 3} m] $m [catch {set foo(3) 3} m] $m [info exists foo]
  lappend r [catch {set arr(1)} m] $m [catch {set arr(1) 3} m] $m [catch {set arr 3} m] $m [array exists arr]
}
puts [p]
namespace eval ::testing {
namespace eval abc {proc xyz {} {}}
namespace eval def {proc xyz {} {}}
trace add command abc::xyz delete "namespace delete ::testing::def {}; #"
trace add command def::xyz delete "namespace delete ::testing::abc {}; #"
}
puts [catch {namespace delete ::testing} m] 
puts $m
puts [namespace exists ::testing]
