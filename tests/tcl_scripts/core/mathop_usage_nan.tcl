# mathop commands name themselves as invoked in wrong # args; ! refuses NaN; 'exponent
# too large' has no error code
namespace eval mo { namespace path ::tcl::mathop }
namespace eval mo {
  foreach c {{! 0 0} {!} {~} {~ 1 2} {% 1} {- } {in 1} {<< 1} {!= 1} {::tcl::mathop::! 1 2}} {
    catch $c m; puts $m
  }
  foreach c {{! NaN} {! nan} {~ NaN} {! {}} {! abc} {! 1.5} {! 0x10} {! 0.0}} { puts [list [catch $c m] $m] }
}
puts [list [catch {expr {!NaN}} m] $m]
puts [list [catch {expr {![string trim " NaN"]}} m] $m]
catch {expr {2**12345678912345}} m o; puts [list $m [dict get $o -errorcode]]
catch {::tcl::mathop::** 2 12135435435354435435342423948763867876} m o; puts [list $m [dict get $o -errorcode]]
