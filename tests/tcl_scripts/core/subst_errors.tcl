catch {subst -bad x} m; puts $m
catch {subst} m; puts $m
catch {subst {$nope}} m; puts $m
