catch {switch} m; puts $m
catch {switch x} m; puts $m
catch {switch x a} m; puts $m
catch {switch x {a}} m; puts $m
catch {switch -bad x {a b}} m; puts $m
catch {switch x a -} m; puts $m
catch {switch x {x - y -}} m; puts $m
