catch {exit abc} m; puts $m
catch {exit 1 2} m; puts $m
exit 0
