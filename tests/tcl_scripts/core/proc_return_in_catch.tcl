proc p {} { catch { return inside }; return after }
puts [p]
proc q {} { set c [catch { return -code break } m]; return "code $c" }
puts [q]
