proc p {} { return one }
puts [p]
proc p {} { return two }
puts [p]
proc caller {} { p }
puts [caller]
proc p {} { return three }
puts [caller]
