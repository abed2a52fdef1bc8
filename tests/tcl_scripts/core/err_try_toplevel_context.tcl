# a top-level try with handler variables runs as a command (Tcl compiles it
# only in a proc): each script's error names it, ("try" body line N) (B17)
try { error boom } on error {m o} { puts [dict get $o -errorinfo] }
try { set x [expr {1/0}] } on error {m o} { puts [dict get $o -errorinfo] }
try { error boom } trap {} {m o} { puts [dict get $o -errorinfo] } finally { puts ok }
proc p {} { try { error boom } on error {m o} { puts [dict get $o -errorinfo] } }
p
eval {try { error boom } on error {m o} { puts [dict get $o -errorinfo] }}
set b { error boom }
try $b on error {m o} { puts [dict get $o -errorinfo] }
catch {try {
  set x 1
  error two
}} m o; puts [dict get $o -errorinfo]
catch {try {error boom} on ok {m} {}} m o; puts [dict get $o -errorinfo]
catch {try {set a 1} on ok {m} {error inh}} m o; puts [dict get $o -errorinfo]
catch {try {set a 1} on ok {m} {
 error inh}} m o; puts [dict get $o -errorinfo]
catch {try {set a 1} finally {error inf}} m o; puts [dict get $o -errorinfo]
catch {try {error boom} on error {m} {} finally {error inf}} m o; puts [dict get $o -errorinfo]
catch {::try {error boom} on error {m} {error again}} m o; puts [dict get $o -errorinfo]
