namespace import ::tcl::mathop::*
puts [list + 1 2 3] [+] [* 2 3 4] [*] [- 10 1 2] [- 5] [/ 10 2] [/ 2.0]
puts [list < 1 2 3] [< 1 3 2] [== 1 1 1] [eq a a] [!= 1 2] [ne a b]
puts [list ** 2 3 2] [% 7 3] [<< 1 3] [>> 8 2] [& 7 3] [| 1 2] [^ 3 1]
puts [list ! 0] [~ 0] [in a {a b}] [ni a {a b}]
puts [::tcl::mathop::+ 5 5]
catch {::tcl::mathop::- } m; puts $m
catch {::tcl::mathop::% 1} m; puts $m
catch {+ a 1} m; puts $m
