puts "outer [string toupper "inner [set x abc]"] end"
puts [list [list [list a]]]
