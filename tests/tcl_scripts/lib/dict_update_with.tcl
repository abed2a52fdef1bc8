proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set p {name Bob age 30}
t dict update p name n age a { set n "Bob Jr"; incr a }
t set p
t dict update p name n { unset n }
t set p
t dict update p missing m { set m 7 }
t set p
t dict update p age a { error oops }
t set p
t dict update nosuch a b {}
t dict update p a
set cfg {db {host localhost port 5432} log {level info}}
t dict with cfg db { set port 6543; set user admin }
t set cfg
t dict with cfg { set log {level debug} }
t set cfg
set flat {x 1 y 2}
t dict with flat { unset x; set y 5 }
t set flat
t dict with nosuch {}
t dict with flat
