proc foo {x} {
  return [expr {$x + 1}]
}
puts [info body foo]
puts [info args foo]
puts [info procs foo]
rename foo bar
puts [info procs bar]
puts "<[info procs foo]>"
