set body {error "from var body"}
catch {if 1 $body}
puts $::errorInfo
catch {foreach x {1} $body}
puts $::errorInfo
catch {while 1 $body}
puts $::errorInfo
