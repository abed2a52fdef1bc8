puts [set x [expr {1 + 2}]]
puts "sum: [expr {$x * 2}] end"
puts [list [list a b] [list c]]
puts [format %s [string toupper abc]]
puts [ set y 4 ]
puts [set z {]}]
puts "[]"
