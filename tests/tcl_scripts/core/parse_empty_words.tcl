puts [llength [list "" {} a]]
puts [list "" {}]
