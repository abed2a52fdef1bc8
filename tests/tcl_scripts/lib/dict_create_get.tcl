proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t dict create a 1 b 2
t dict create a 1 a 2
t dict create
t dict create a
t dict get {a 1 b 2} b
t dict get {a 1 b {c 3}} b c
t dict get {a 1 b 2}
t dict get {a 1} z
t dict get {a {b 1}} a z
t dict get {a 1 b} a
t dict get
t dict size {a 1 b 2 c 3}
t dict size {}
t dict size {a}
t dict keys {a 1 b 2 ab 3}
t dict keys {a 1 b 2 ab 3} a*
t dict values {a 1 b 2 c 12}
t dict values {a 1 b 2 c 12} 1*
t dict exists {a {b 1}} a b
t dict exists {a {b 1}} a c
t dict exists {a 1} a b
t dict exists {bad} a
t dict exists {a 1}
