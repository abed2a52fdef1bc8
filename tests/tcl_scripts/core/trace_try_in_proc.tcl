proc p {} {
  try {
    set a 1
    error x
  } finally {}
}
catch p; puts $::errorInfo
proc q {} {
  try {
    error y
  } on error {m} {
    error "handler $m"
  }
}
catch q; puts $::errorInfo
catch {try {error z} finally {}}; puts $::errorInfo
proc r {} {
  catch {
    set b 1
    error inner
  } m o
  puts [dict get $o -errorline]
  puts [dict get $o -errorinfo]
}
r
try {
  error top
} on error {m o} {puts [dict get $o -errorline]}
