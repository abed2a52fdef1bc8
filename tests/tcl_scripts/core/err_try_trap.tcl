proc t {code} {
  try {
    throw $code "message"
  } trap {A B} {m} {
    return "AB: $m"
  } trap {A} {m} {
    return "A: $m"
  } on error {m} {
    return "other: $m"
  }
}
puts [t {A B C}]
puts [t {A C}]
puts [t {Z}]
try { throw {X Y} hi } trap X {m o} { puts "[dict get $o -errorcode] $m" }
