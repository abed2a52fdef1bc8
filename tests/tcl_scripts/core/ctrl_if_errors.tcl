catch {if} m; puts $m
catch {if 1} m; puts $m
catch {if 1 {} else} m; puts $m
catch {if 1 {} elseif} m; puts $m
catch {if abc {}} m; puts $m
catch {if {"abc"} {}} m; puts $m
catch {if 0 {} else {} extra} m; puts $m
catch {if {1 +} {}} m; puts $m
