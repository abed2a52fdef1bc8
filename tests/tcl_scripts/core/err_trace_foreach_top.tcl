catch {foreach x {1 2} {
    if {$x == 2} {
        error "at two"
    }
}}
puts $::errorInfo
