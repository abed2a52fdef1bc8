puts [info level]
namespace eval n { puts [info level] }
proc p {} { namespace eval n { info level } }
puts [p]
