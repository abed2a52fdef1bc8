proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s abcdefghij
foreach i {0 5 end end-3 end+0 2+3 7-2 -1 10 end-10 end+1 0x2 010} {
  puts "$i: [string index $s $i] [string range $s $i end]"
}
t string index $s end-x
t string index $s 1.0
t string index $s ""
t string index $s 5+x
