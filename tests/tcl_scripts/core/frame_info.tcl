# info frame: depth, and the keys of each frame (proc bodies built at run time,
# so tclsh reports them as procs, not as lines of this file)
puts [info frame]
puts [dict get [info frame 0] cmd]
puts [dict get [info frame 0] type]
set body {
    set here [info frame 0]
    list [info frame] [dict get $here type] [dict get $here line] \
        [dict get $here cmd] [dict get $here proc] [dict get $here level] \
        [dict get [info frame -1] cmd] [dict get [info frame -1] level]
}
proc p {a} $body
puts [p 5]
proc outer {} [list p 6]
puts [outer]
puts [dict get [info frame 1] type]
foreach script {
    {info frame 10}
    {info frame -10}
    {info frame a}
    {info frame 1 2}
} {
    puts "[catch $script msg] $msg"
}
