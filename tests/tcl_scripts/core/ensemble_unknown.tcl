# an ensemble's -unknown handler and the wrong # args rewrite of its targets
proc show {script} {
    set r [catch {uplevel 1 $script} m o]
    puts "$script -> $r {$m}"
    if {$r == 1} {puts "  [dict get $o -errorcode] | [dict get $o -errorinfo]"}
}
proc handler {ens sub args} {
    lappend ::log [list $ens $sub $args]
    if {$sub eq "make"} {
        namespace ensemble configure $ens -map [dict merge [namespace ensemble configure $ens -map] {made ::made}]
        return {}
    }
    if {$sub eq "redirect"} {return {list redirected}}
    if {$sub eq "bad"} {return "\{"}
    if {$sub eq "brk"} {return -code break}
    error "no $sub"
}
proc made {args} {return "made $args"}
namespace ensemble create -command e -map {a ::made} -unknown handler
show {e a 1}
show {e make}
show {e made 2}
show {e redirect x y}
show {e bad}
show {e brk}
show {e other 1 2}
puts $log
proc target {x y} {}
namespace ensemble create -command e2 -map {s2 target}
namespace ensemble create -command e1 -map {s1 e2}
show {e1 s1 s2 a}
show {e1 s s a}
proc bb {c d {e f} args} {list $c $args}
namespace ensemble create -command a -map {b {bb foo}}
show {a b}
namespace ensemble create -command sis -map {b {string is}}
show {sis b boolean}
show {sis b boolean yes}
namespace ensemble create -command pe -map {s target} -parameters {{p q}}
show {pe}
show {pe 1 s}
# an abbreviated subcommand passed on as a parameter is shown in full
proc target2 {x y} {}
namespace ensemble create -command f2 -map {s2 target2}
namespace ensemble create -command f1 -map {s1 f2} -parameters foo
set s s
show {f1 $s s1 a}
show {f1 $s $s a}
show {f1 s2 s a}
