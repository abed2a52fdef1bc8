# info commands/procs/vars/globals and namespace children list a namespace's
# names in Tcl's hash-table order (tclHash.c), not in the order they were made
namespace eval ns {
  proc b {} {}; proc a {} {}; proc c10 {} {}; proc c2 {} {}
  variable z 1; variable y 2; variable x10 3; variable x2 4
  namespace eval k {}; namespace eval j {}; namespace eval i10 {}; namespace eval i2 {}
}
puts [info commands ::ns::*]
puts [info procs ::ns::*]
puts [info vars ::ns::*]
puts [namespace children ::ns]
puts [namespace children ::ns i*]
namespace eval ns { puts [info vars x*]; puts [info procs c*] }
for {set i 0} {$i < 30} {incr i} { namespace eval big "proc p[expr {$i * 37 % 101}] {} {}; variable v$i $i; namespace eval c$i {}" }
puts [info procs ::big::*]
puts [info vars ::big::*]
puts [namespace children ::big]
set ::g10 1; set ::g2 1; set ::g3 1; set ::gx 1
puts [info globals g*]
puts [expr {[info globals] eq [uplevel #0 {info vars}]}]
proc q {} { set z 1; set y 2; set x10 3; set x2 4; puts [info locals]; puts [info vars] }
q
