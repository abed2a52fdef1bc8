catch {error first}
set saved $::errorInfo
catch {set x 1}
puts [string equal $saved $::errorInfo]
