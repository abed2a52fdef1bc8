proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp {(\w+)@(\w+)\.com} "mail bob@example.com now" all user host
puts "$all|$user|$host"
t regexp {(a)|(b)} b all x y
puts "<$all><$x><$y>"
t regexp -indices {(a)|(b)} b all x y
puts "<$all><$x><$y>"
t regexp {nomatch} abc all
t info exists all
t regexp {(x)(y)(z)} xyz a b c d e
puts "$a $b $c <$d> <$e>"
t regexp -all {(\d)} "a1b2c3" m d
puts "$m $d"
t regexp -all -indices {(\d)} "a1b2c3" m d
puts "$m $d"
