catch {expr {sqrt(-1)}} m; puts $m
catch {expr {log(-1)}} m; puts $m
catch {expr {log(0)}} m; puts "log0 $m"
catch {expr {acos(2)}} m; puts $m
catch {expr {sqrt("x")}} m; puts $m
catch {expr {abs("x")}} m; puts $m
catch {expr {nofunc(1)}} m; puts $m
catch {expr {sin()}} m; puts $m
catch {expr {sin(1, 2)}} m; puts $m
catch {expr {max()}} m; puts $m
catch {expr {fmod(1, 0)}} m; puts $m
catch {expr {isqrt(-4)}} m; puts $m
catch {expr {int("z")}} m; puts $m
