proc p {} { global zz; info exists zz }
p
namespace eval ns { set zz 5 }
puts "[info exists ::zz] [info exists ::ns::zz]"
set a 1
proc q {} { global a; unset a }
q
namespace eval ns { set a 7 }
puts "[info exists ::a] [info exists ::ns::a]"
proc r {} { global b; namespace eval ::ns2 { set b 3 }; info exists ::b }
puts [r]
puts "[info exists ::b] [info exists ::ns2::b]"
set g 1
proc s {} { global g; unset g; set g 2 }
s
puts $g
