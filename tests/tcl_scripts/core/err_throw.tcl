catch {throw {MY CODE} "text"} m o
puts $m
puts [dict get $o -errorcode]
catch {throw {} x} m; puts $m
catch {throw a} m; puts $m
