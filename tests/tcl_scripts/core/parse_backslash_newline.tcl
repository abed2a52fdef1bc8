set a [list 1 \
     2 \
   3]
puts $a
puts "abc\
      def"
puts {abc\
      def}
