# errors of trace itself and errors raised by traces
proc tr args {}
foreach script {
    {trace}
    {trace bogus}
    {trace add}
    {trace add variable}
    {trace add variable x bogus tr}
    {trace add variable x {} tr}
    {trace add bogus x write tr}
    {trace add execution nope enter tr}
    {trace add execution tr bogus tr}
    {trace add command tr bogus tr}
    {trace add command tr {} tr}
    {trace info}
    {trace info variable}
    {trace info variable a b}
    {trace info command nope}
    {trace variable}
    {trace variable y q tr}
    {trace vdelete a b}
    {trace vinfo}
    {trace remove variable}
    {trace remove execution tr enter}
    {trace add variable ::nope::x write tr}
} {
    puts "[catch $script msg] $msg"
}
set s 1
puts [catch {trace add variable s(1) write tr} m]$m
puts [list [trace info variable nonexistent]]

trace add variable y write {error boom}
puts [catch {set y 3} m]
puts "$m | $::errorCode | [set y]"
puts $::errorInfo
trace add variable z read {error rrr}
puts [catch {set z} m]
puts "$m | $::errorCode"
trace add variable arr write {error nope}
puts [catch {set arr(k) v} m]
puts "$m | $::errorCode"
trace add variable u unset {error ignored}
set u 1
puts [catch {unset u} m]$m
