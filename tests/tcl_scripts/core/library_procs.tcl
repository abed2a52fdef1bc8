# the procs tclsh's library gives every interpreter: parray, auto_*, the word helpers
proc show {script} {
    set r [catch {uplevel 1 $script} m]
    puts "$script -> $r {$m}"
}
array set colours {red 1 green 22 blue 333 b 4}
parray colours
parray colours b*
parray colours nomatch
proc inproc {} {array set local {x 1 yy 2}; parray local}
inproc
set scalar 1
show {parray scalar}
show {parray nosuch}
show {parray}
show {parray a b c}
show {auto_execok sh}
show {auto_execok no-such-program-here}
show {auto_execok {}}
show {auto_execok /no/such/path}
show {auto_execok}
show {auto_qualify foo ::a}
show {auto_qualify ::foo ::a}
show {auto_qualify a::foo ::b}
show {auto_qualify foo ::}
show {auto_qualify foo ::a::b}
show {auto_qualify a::foo ::}
show {auto_qualify ::a::foo ::b}
show {auto_qualify foo}
show {auto_load nosuch}
set auto_index(lazy) {proc ::lazy {} {return loaded}}
show {auto_load lazy}
show {lazy}
show {auto_load}
show {auto_import ::nosuch::*}
foreach s {"ab cd" "ab" "  ab  " "a.b" "" "ab cd ef" "x_y1 z"} {
    set out {}
    for {set i -1} {$i <= [string length $s] + 1} {incr i} {
        lappend out [list $i [tcl_wordBreakAfter $s $i] [tcl_wordBreakBefore $s $i] \
            [tcl_endOfWord $s $i] [tcl_startOfNextWord $s $i] [tcl_startOfPreviousWord $s $i]]
    }
    puts "{$s}: $out"
}
show {tcl_endOfWord a}
show {tcl_endOfWord a x}
show {tcl_wordBreakBefore "ab cd" end}
show {tcl_wordBreakAfter "ab cd" end-3}
set auto_index(foo) {proc foo {} {return 1}}
proc foo {} {return 2}
auto_execok sh
show {auto_reset}
show {list [info commands foo] [info exists auto_index] [array size auto_index] [info exists auto_execs]}
show {auto_reset x}
show {tclLog}
tclLog "to stderr"
