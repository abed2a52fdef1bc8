# a comment
puts one ;# trailing comment
# comment with continuation \
puts not-run
puts two
  # indented comment
puts "# not a comment"
proc p {} {
   # comment in body
   return ok
}
puts [p]
