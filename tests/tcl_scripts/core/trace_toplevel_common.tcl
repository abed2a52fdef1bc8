# top-level (direct) traces of common errors
set l [list 1 2]
catch {set x [lindex $l [expr {1 + "a"}]]}
puts $::errorInfo
foreach x {1 2} {
    if {$x == 2} {
        catch {error "in foreach $x"}
        puts $::errorInfo
    }
}
proc helper {v} { expr {$v * 2} }
catch {set y [helper abc]}
puts $::errorInfo
set r [catch {
    set a 1
    helper x
} m o]
puts [dict get $o -errorline]
puts [dict get $o -errorinfo]
while {1} {
    set e [catch {helper q} m]
    break
}
puts $::errorInfo
lindex {a b} [helper z]
