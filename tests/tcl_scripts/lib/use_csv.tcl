set csv "name,area,volume\nsphere,12.566,4.189\ncube,6,1\n"
set lines [split [string trimright $csv \n] \n]
set header [split [lindex $lines 0] ,]
foreach line [lrange $lines 1 end] {
    set rec {}
    foreach h $header v [split $line ,] { dict set rec $h $v }
    puts [dict get $rec name]=[format %.1f [dict get $rec area]]
}
puts [join [lmap l [lrange $lines 1 end] {lindex [split $l ,] 0}] |]
