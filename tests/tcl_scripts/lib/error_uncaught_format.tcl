proc fmt {v} { format "%d items" $v }
puts [fmt 3]
puts [fmt three]
