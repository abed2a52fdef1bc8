proc p {} {
    # a comment with { brace
    return ok
    # }
}
catch {p} m
puts $m
