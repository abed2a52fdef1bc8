catch {apply {{x} {
   expr {$x + "a"}
}} 1}
puts $::errorInfo
