# What `return` with other codes at a sourced file's top level gives.
set dir [file join [pwd] [file dirname [info script]]]
set f [file join /tmp rqs_source_return_[pid].tcl]
foreach body {{return -code return x} {return -code 7 y} {return -code break}
              {return -code continue} {return -code error -errorcode {A B} boom}
              {return -level 2 z} {return w}} {
    set ch [open $f w]
    puts $ch $body
    close $ch
    proc p {} [list source $f]
    set r [catch p m o]
    puts "proc: $body => $r {$m} [dict get $o -code] [dict get $o -level]"
    set r [catch {source $f} m o]
    puts "top: $body => $r {$m} [dict get $o -code] [dict get $o -level]"
}
file delete $f
