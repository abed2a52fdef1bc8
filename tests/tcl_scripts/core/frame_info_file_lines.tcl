# a proc defined in a file reports type source, the file's name and lines (B16)
proc sd {} {
    # comment
    return [dict remove [info frame 0] file]
}
proc outer {} {
    proc inner {} {
        return [dict remove [info frame 0] file]
    }
    return [inner]
}
set b {return [info frame 0]}
proc nb {} $b
namespace eval ns {
    proc np {} { return [dict remove [info frame 0] file] }
}
proc w {} {
  set r {}
  for {set i 0} {$i < 1} {incr i} {
      lappend r [dict remove [info frame 0] file]
  }
  if {1} {
    lappend r [dict remove [info frame 0] file]
  }
  foreach x {1} { lappend r [dict remove [info frame -1] file] }
  return $r
}
proc e {} { eval {dict remove [info frame 0] file} }
puts [sd]
puts [outer]
puts [nb]
puts [ns::np]
foreach x [w] { puts $x }
puts [e]
proc lvl {} {
   set n [info frame]
   set out {}
   for {set i 1} {$i <= $n} {incr i} { lappend out [dict remove [info frame $i] cmd file] }
   return $out
}
proc l2 {} {
  lvl
}
foreach f [l2] { puts $f }
puts [file tail [dict get [info frame 0] file]]
