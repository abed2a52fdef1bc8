proc f {x} {
  if {$x > 0} {
    error "bad x: $x"
  }
}
puts start
f 3
