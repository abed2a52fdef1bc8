# A syntax error in a compiled body: what ran before it runs, ::errorInfo names the command
# around it once more (Tcl compiles the error into that command's bytecode); errorCode NONE (issue 18)
proc p {} {puts hi; set a {b}c}
catch p m; puts "1 $m | $::errorInfo"
catch {puts ho; set a {b}c} m; puts "2 $m | $::errorInfo"
set i 0
catch {while {$i < 2} {incr i; puts w$i; set a {b}c}} m; puts "3 $m | $::errorInfo"
catch {if 1 {puts if1; set a {b}c}} m; puts "4 $m | $::errorInfo"
catch {foreach x {1 2} {puts fe$x; set a {b}c}} m; puts "5 $m | $::errorInfo"
catch {eval {puts ev; set a {b}c}} m; puts "6 $m | $::errorInfo"
catch {uplevel #0 {puts up; set a {b}c}} m; puts "7 $m | $::errorInfo"
proc q {} { if 1 {puts q1; set a {b}c} }
catch q m; puts "8 $m | $::errorInfo"
proc r {} { set i 0; while {$i < 2} {incr i; puts r$i; set a {b}c} }
catch r m; puts "9 $m | $::errorInfo"


proc p2 {} {catch {if 1 {while 1 {set a {b}c}}}; puts $::errorInfo}
p2
proc p3 {} {if 1 {foreach x 1 {set a {b}c}}}
catch p3; puts $::errorInfo
set i 0
catch {
while {$i < 3} {
    incr i
    if {$i == 2} { error "i is 2" }x
}
}
puts $::errorInfo
catch {if 1 {
  set x {a}b
}}
puts $::errorInfo
catch {foreach x 1 {
  set x {a}b
}}
puts $::errorInfo
proc p {} {
 set x {a}b
}
catch p
puts $::errorInfo
catch {eval {set a {b}c}}; puts $::errorCode
catch {set a {b}c}; puts $::errorCode
proc p {} {set a {b}c}
catch p; puts $::errorCode
catch {eval {set a "b"c}}; puts $::errorCode
foreach s [list "set a \[b" "set a \{b" "set a \"b" "set a \$\{b" "set a \$b(" "set a \$b(\[x" "\}" "set a \\"] {
  catch {eval $s}; puts "$s: $::errorCode"
  catch {subst $s}; puts "subst $s: $::errorCode"
}
catch {expr {1 +}}; puts $::errorCode
catch {list {a}b}; puts $::errorCode
catch {llength {{a}b}}; puts $::errorCode
catch {llength "a \"b"}; puts $::errorCode
catch {set a {b}þÿ}; puts $errorInfo
catch {set a {b}Ã©}; puts $errorInfo
catch {set a {b}x}; puts $errorInfo
catch {set a "b"Ã©}; puts $errorInfo
