catch {error} m; puts $m
catch {error a b c d} m; puts $m
catch {error "multi word"} m; puts $m
catch {error msg ""} m o; puts [dict get $o -errorinfo]
