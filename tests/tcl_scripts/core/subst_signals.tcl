# subst: return/break/continue inside [...] and in a variable's index (subst(n)), and
# the complete commands before a syntax error in [...] run first (Tcl's subst.test 5.7, 8, 10-12)
puts [catch {subst {a [return -code error boom] b}} m]$m|[info exists ::errorCode]
puts [catch {subst {a [return -code 5 five] b}} m]$m
puts [catch {subst {a [return -level 2 lv2] b}} m]$m
proc p {} {set r [subst {a [return -level 2 lv2] b}]; return "after $r"}
puts [catch p m]$m
proc q {} {subst {a [return x] b}}
puts [q]
puts [catch {subst {a $x([return idx]) b}} m]$m
set x(idx) IDX
puts [catch {subst {a $x([return idx]) b}} m]$m
puts [catch {subst {a [error e1] b}} m]$m
puts [catch {subst {a[set q 1]$b(}} m]$m
puts [catch {subst {x[break]y}} m]$m
puts [catch {subst {x[continue]y}} m]$m
puts [catch {subst {x[expr {1/0}]y}} m]$m
puts [catch {subst {a [return x; set b {}{}] b}} m]$m
puts [catch {subst {a [break; set b {}{}] b}} m]$m
puts [catch {subst {a [continue; set b {}{}] b}} m]$m
puts [catch {subst {a [set q 4; set b {}{}] b}} m]$m
puts [catch {subst {a $x([break]) b}} m]$m
puts [catch {subst {a $x([continue]) b}} m]$m
puts [catch {subst {a $x(1[continue]) b}} m]$m
puts [catch {subst {a [set q 2]b[set q 3; set}} m][list $m $q]
puts [catch {subst {a [set q 5]b[set q 6; set x "}} m][list $m $q]
puts [catch {subst {a [set q 7]b[set q 8]}} m][list $m $q]
puts [catch {subst {x[break]y}} m]$m
puts [catch {subst {x[continue]y}} m]$m
puts [catch {subst {x[expr {1/0}]y}} m]$m
puts [catch {subst {x[set q 9; set r [set s 1; set t {}{}]]}} m][list $m $q]
puts [catch {subst -nocommands {x[set q 9]$q}} m]$m
puts [catch {subst {x\[set q 9]$q}} m]$m
puts [catch {subst {a[set q 1;   }} m]$m; puts [catch {subst "a\[set q 1;\n#c"} m]$m; puts [catch {subst {a[}} m]$m; puts [catch {subst {[set x 1;]}} m]$m
