puts "about to exit"
exit 3
puts never
