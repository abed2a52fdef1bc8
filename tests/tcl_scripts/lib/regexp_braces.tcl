# regexp: a '{' not followed by a digit is a plain character (REG_UBRACES REG_UUNSPEC); after a digit, a bound or an error (issue 18)
foreach r [list "a{(b)}" "{(a)}" "x\{" "x{a}" "x{1}" "x{1,a}" "\u00fe{(a)(b(c))}" "^{a}" "({a})" "a|{b}" "x{,}" "{" "a{" "{1}"] {puts "$r -> [catch {regexp -about $r} m] $m"}
foreach r [list "x{1" "x{1," "x{1,2" "x{1a}" "x{1,2a}" "x{12}" "x{1,}" "x{01}" "x{ 1}" "x{999}" "x{2,1}" "a{1}{2}"] {puts "$r -> [catch {regexp -about $r} m] $m"}
