catch {namespace eval foo {
    set x 1
    error "ns err"
}}
puts $::errorInfo
