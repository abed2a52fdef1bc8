proc p {} {
  dict for {k v} {a 1 b 2} {
    if {$k eq "b"} {
      error "at $k"
    }
  }
}
catch p; puts $::errorInfo
proc m {} {
  dict map {k v} {a 1 b 2} {
    expr {$v * 10}
  }
}
puts [m]
proc brk {} { set n 0; dict for {k v} {a 1 b 2 c 3} { if {$k eq "b"} break; incr n }; return $n }
puts [brk]
catch {dict for {k v} {a 1} { error top }}; puts $::errorInfo
