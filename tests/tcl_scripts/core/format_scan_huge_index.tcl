# A %n$ index past a C int: Tcl reads it with strtoul into an int, so it
# wraps (4294967297 is 1) or goes negative (out of range) -- never a huge
# array (a scan with no variables sizes its result by the largest index)
foreach idx {0 1 2 3 2147483647 2147483648 4294967296 4294967297 4294967298 199999999999999999999999} {
  puts "format $idx: [list [catch {format "%${idx}\$d" 7 8} m] $m]"
  puts "scan $idx: [list [catch {scan {12 34} "%2\$d %${idx}\$d" a b} m] $m]"
}
puts [list [catch {scan {12 34} {%2$d %199999999999999999999999$d}} m] $m]
puts [list [catch {scan {12 34} {%4294967297$d}} m] $m]
