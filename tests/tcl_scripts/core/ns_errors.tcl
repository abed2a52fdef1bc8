catch {namespace} m; puts $m
catch {namespace bogus} m; puts $m
catch {namespace qualifiers} m; puts $m
catch {namespace import nonamespace} m; puts $m
