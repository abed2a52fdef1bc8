# timerate: argument errors, result shape, counts, and what break/continue/return/error do
foreach script {
    {timerate}
    {timerate a b c d}
    {timerate a b c}
    {timerate a b}
    {timerate -overhead b {} a b}
    {timerate -overhead 1}
    {timerate "foreach a {c d e} \{" 10}
    {timerate {error foo} 1}
} {
    puts "[catch $script msg] $msg"
}
puts $errorInfo
puts [timerate {} 0 0]
puts [regexp {^\d+(?:\.\d+)? \ws/# 1 # \d+(?:\.\d+)? #/sec \d+(?:\.\d+)? net-ms$} [timerate {} 0]]
puts [lindex [timerate {set a 1} 1000 7] 2]
puts [lindex [timerate -direct {set a 1} 1000 3] 2]
puts [lindex [timerate {break} 1000] 2]
set n 0
puts [lindex [timerate {incr n; continue} 1000 5] 2]
puts $n
set x 0
proc r1 {} {upvar x x; timerate {incr x; return "r1"; incr x} 1000 10}
puts "[r1] $x"
puts [lrange [timerate -overhead 0 {set b 2} 1000 4] 1 3]
