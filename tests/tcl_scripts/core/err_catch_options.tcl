catch {set x 5} r o
puts [dict get $o -code],[dict get $o -level]
catch {error msg} r o
puts [dict get $o -code],[dict get $o -level],[dict get $o -errorcode]
puts [dict get $o -errorinfo]
catch {error msg inf CODE} r o
puts [dict get $o -errorcode]
puts [dict get $o -errorinfo]
catch {return -code error -errorcode {X Y} m} r o
puts [dict get $o -code] [dict get $o -errorcode]
catch break r o; puts [dict get $o -code]
catch {return val} r o; puts "$r [dict get $o -code] [dict get $o -level]"
