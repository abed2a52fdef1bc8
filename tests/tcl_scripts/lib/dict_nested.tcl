proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set db {}
dict set db users alice age 30
dict set db users alice city NY
dict set db users bob age 25
t dict get $db users alice
t dict get $db users bob age
t dict keys [dict get $db users]
t dict exists $db users carol
t dict exists $db users alice city
dict unset db users alice city
t set db
dict set db users bob age 26
t dict get $db users bob
dict lappend db log "first entry"
dict lappend db log "second"
t dict get $db log
t llength [dict get $db log]
dict with db users bob { incr age }
t dict get $db users bob age
