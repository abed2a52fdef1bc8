puts [namespace qualifiers ::a::b::c]
puts [namespace qualifiers a::b]
puts "<[namespace qualifiers c]>"
puts [namespace tail ::a::b::c]
puts [namespace tail c]
puts "<[namespace tail ::a::]>"
puts [namespace qualifiers ::c]
