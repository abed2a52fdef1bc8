puts [list {} { } {  }]
puts [llength [list {} { } {  }]]
puts "<[lindex [list { }] 0]>"
