proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t list "a b" "c\{" "d\}" "e\\" "f\"" "\$g" "h;" "i\[" "#j"
t list "{" "}" "{}" "\\"
t list "a\{b" "a\}b"
t list "\{a b\}"
t lindex [list "a b" c] 0
t llength [list "a b" {} c]
t join [list "a b" "c d"] |
t concat [list "a b"] [list c]
t list \n \t " "
t string length [list "\n"]
