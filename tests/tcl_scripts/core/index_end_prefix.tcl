# Indices: "e" and "en" alone are end (Tcl 8.6 compares the prefix given), not with an offset (issue 18)
puts "e: [catch {lindex {a b c} {e}} m] $m"; puts "e: [catch {lrange {a b c} {e} end} m] $m"; puts "e: [catch {string index abc {e}} m] $m"
puts "en: [catch {lindex {a b c} {en}} m] $m"; puts "en: [catch {lrange {a b c} {en} end} m] $m"; puts "en: [catch {string index abc {en}} m] $m"
puts "end: [catch {lindex {a b c} {end}} m] $m"; puts "end: [catch {lrange {a b c} {end} end} m] $m"; puts "end: [catch {string index abc {end}} m] $m"
puts "en-1: [catch {lindex {a b c} {en-1}} m] $m"; puts "en-1: [catch {lrange {a b c} {en-1} end} m] $m"; puts "en-1: [catch {string index abc {en-1}} m] $m"
puts "e-1: [catch {lindex {a b c} {e-1}} m] $m"; puts "e-1: [catch {lrange {a b c} {e-1} end} m] $m"; puts "e-1: [catch {string index abc {e-1}} m] $m"
puts "e+0: [catch {lindex {a b c} {e+0}} m] $m"; puts "e+0: [catch {lrange {a b c} {e+0} end} m] $m"; puts "e+0: [catch {string index abc {e+0}} m] $m"
puts "endx: [catch {lindex {a b c} {endx}} m] $m"; puts "endx: [catch {lrange {a b c} {endx} end} m] $m"; puts "endx: [catch {string index abc {endx}} m] $m"
puts ": [catch {lindex {a b c} {}} m] $m"; puts ": [catch {lrange {a b c} {} end} m] $m"; puts ": [catch {string index abc {}} m] $m"
puts "ex: [catch {lindex {a b c} {ex}} m] $m"; puts "ex: [catch {lrange {a b c} {ex} end} m] $m"; puts "ex: [catch {string index abc {ex}} m] $m"
puts "< end>: [catch {lindex {a b c} { end}} m] $m"
puts "<end >: [catch {lindex {a b c} {end }} m] $m"
puts "< e>: [catch {lindex {a b c} { e}} m] $m"
puts "<e >: [catch {lindex {a b c} {e }} m] $m"
puts "<end-1 >: [catch {lindex {a b c} {end-1 }} m] $m"
puts "<end- 1>: [catch {lindex {a b c} {end- 1}} m] $m"
puts "<end+-1>: [catch {lindex {a b c} {end+-1}} m] $m"
puts "< 1>: [catch {lindex {a b c} { 1}} m] $m"
puts "<1 >: [catch {lindex {a b c} {1 }} m] $m"
puts "<1+ 1>: [catch {lindex {a b c} {1+ 1}} m] $m"
puts "< 1+1>: [catch {lindex {a b c} { 1+1}} m] $m"
puts "<end-0x1>: [catch {lindex {a b c} {end-0x1}} m] $m"
puts "<end--1>: [catch {lindex {a b c} {end--1}} m] $m"
puts "<END>: [catch {lindex {a b c} {END}} m] $m"
proc p {} {
  set l {a b c}
  puts [lindex $l e]; puts [lindex $l en]; puts [lrange $l en end]; puts [string index abc e]
  puts [lreplace $l e e X]; puts [linsert $l en Y]; puts [lset l e Z]; puts [string range abcd e en]
  puts [catch {lindex $l e-1} m]$m; puts [lsearch -start e $l c]
  puts [string replace abc e e Q]
}
p
