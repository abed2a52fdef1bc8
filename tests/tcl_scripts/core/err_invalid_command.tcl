catch {nosuchcommand a b} m; puts $m
catch {[list a b] c} m; puts $m
catch {"a b"} m; puts $m
nosuch
