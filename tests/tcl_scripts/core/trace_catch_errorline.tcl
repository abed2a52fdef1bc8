catch {
    set a 1
    set b 2
    error "line four"
} m o
puts [dict get $o -errorline]
proc p {} {
    set x 1

    error here
}
catch p m o
puts [dict get $o -errorline]
puts [dict get $o -errorinfo]
