catch {expr {1 / 0}} m; puts $m
catch {expr {1 % 0}} m; puts $m
catch {expr {1.0 / 0}} m; puts $m
catch {expr {0.0 / 0}} m; puts $m
catch {expr {"a" + 1}} m; puts $m
catch {expr {1 - "b"}} m; puts $m
catch {expr {"" * 2}} m; puts $m
catch {expr {-"x"}} m; puts $m
catch {expr {1.5 % 2}} m; puts $m
catch {expr {0 ** -1}} m; puts $m
catch {expr {"x" < 1}} m; puts "ok: $m"
