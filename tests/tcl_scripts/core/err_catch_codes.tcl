puts [catch {set x 1}]
puts [catch {error boom}]
puts [catch {return x}]
puts [catch {break}]
puts [catch {continue}]
puts [catch {return -code 7 x}]
puts [catch {set x 1} r]; puts $r
puts [catch {error boom} r]; puts $r
catch {return -level 0 -code 3} r; puts [catch {return -level 0 -code 3}]
