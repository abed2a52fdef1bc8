proc p {x} {
    switch $x {
        a {
            error "in a"
        }
        default { return ok }
    }
}
catch {p a}
puts $::errorInfo
catch {switch b {b {error "top switch"}}}
puts $::errorInfo
