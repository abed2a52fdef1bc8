# apply: a lambda that is not a 2- or 3-element list, a list or not, is
# "can't interpret ... as a lambda expression" (SetLambdaFromAny); an error
# in its body quotes the lambda to 60 bytes of whole characters (MakeLambdaError)
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t apply "\{a b"
t apply {{a} b c d}
t apply {a}
t apply "a \{"
t apply "{a} \"b"
catch {apply "\{a b"} m o; puts [dict get $o -errorcode]; puts $::errorInfo
catch {apply {{{a b c}} {}}} m o; puts $m; puts [dict get $o -errorcode]; puts $::errorInfo
catch {apply [list {{} {}} [string repeat x 100]]} m o; puts $::errorInfo
foreach body [list "error boom; [string repeat y 100]" "error boom; [string repeat \u00e9 100]" \
                  "error boom; [string repeat \u20ac 100]" "error boom; [string repeat \0 100]" \
                  "error boom; # [string repeat y 10]" "error boom;[string repeat y 35]"] {
  catch {apply [list x $body] 1} m o
  puts $::errorInfo
}
catch {apply [list x "error boom" nosuch] 1} m o; puts $::errorInfo
catch {apply [list x "error boom" [string repeat z 100]] 1} m o; puts $::errorInfo
