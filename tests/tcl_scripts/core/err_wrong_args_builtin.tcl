foreach cmd {set unset incr append lappend upvar uplevel rename proc catch error eval expr foreach while for if switch return info namespace array subst source apply throw try} {
    catch {$cmd} m
    puts "$cmd: $m"
}
