foreach x {a b} {
    if {[catch {error "err $x"} m]} { puts "caught $m" }
}
puts [catch {foreach x {1} {error inner}} m]
puts $m
