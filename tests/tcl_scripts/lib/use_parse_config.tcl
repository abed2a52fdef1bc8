set cfg {
# comment line
grid = 32 64 128
threshold=0.5
name = marching cubes
}
set d {}
foreach line [split $cfg \n] {
    set line [string trim $line]
    if {$line eq "" || [string index $line 0] eq "#"} continue
    if {[regexp {^(\w+)\s*=\s*(.*)$} $line -> key value]} {
        dict set d $key $value
    }
}
dict for {k v} $d { puts "$k: <$v>" }
puts [llength [dict get $d grid]]
puts [expr {[dict get $d threshold] * 2}]
