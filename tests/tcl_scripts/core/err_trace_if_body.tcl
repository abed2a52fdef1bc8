proc p {} {
    if {1} {
        set a 1
        set b $nope
    }
}
catch p
puts $::errorInfo
