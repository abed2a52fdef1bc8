# package: require, provide, present, ifneeded, versions, forget, unknown, prefer, vcompare, vsatisfies
package require Tcl 8.6
proc show {script} {
    set r [catch {uplevel 1 $script} m o]
    puts "$script -> $r {$m} [expr {$r == 1 ? [dict get $o -errorcode] : {}}]"
    if {$r == 1 && [string match {*("package*} [dict get $o -errorinfo]]} {puts "  [dict get $o -errorinfo]"}
}
show {package require Tcl 8.5}
show {package require Tcl 8.6-}
show {package require Tcl 9}
show {package require Tcl 9 10-}
show {package require -exact Tcl 8.6}
show {package require -exact Tcl [info patchlevel]}
show {expr {[package provide Tcl] eq [info patchlevel]}}
show {expr {[package present Tcl] eq [info patchlevel]}}
foreach {a b} {1.0 1.0.0 1.0 1.0.1 1.0a1 1.0 1.0b1 1.0a2 1.0b1 1.0.0 8.6 8.10 01.2 1.2 1.2b3.4 1.2
               1.x 1 1..2 1 1a 1 .1 1 {} 1 1.2a1b2 1 1.2.b3 1.2} {
    show [list package vcompare $a $b]
}
foreach {v r} {1.2 1.2-1.2 1.2.1 1.2-1.2 1.2 1 2.0 1 2.0 1- 2.0 1-2 1.9 1-2 2.0 2-1 1.5 2-1
               1.0a1 1.0 1.0a1 1.0a0 8.6.13 8.6 8.6.13 8 8.6.13 8.5-8.6 1.0 x 1.0 1--2 x 1 1.0 1.0-x} {
    show [list package vsatisfies $v $r]
}
show {package vsatisfies 2.0 1.5 2.0}
show {package vsatisfies 1.0}
show {package present foo}
show {package present -exact foo 1}
show {package require foo}
show {package require foo 1.0 2.0-}
show {package require -exact foo 1.0}
show {package provide foo 1.0}
show {package provide foo 1.0}
show {package provide foo}
show {package provide foo 2.0}
show {package provide foo x}
show {package require foo 2}
show {package require foo 1.0}
show {package require foo 0-}
show {package present foo 0.9}
show {package require -exact foo 1.1}
show {package require -exact foo}
show {package require foo -exact 1.0}
show {package require}
show {package present}
show {package ifneeded bar 1.0 {package provide bar 1.0; set ::barloaded 1}}
show {package ifneeded bar 2.0 {package provide bar 2.0}}
show {package ifneeded bar 3.0a1 {package provide bar 3.0a1}}
show {package ifneeded bar 1.0}
show {package ifneeded bar 1.5}
show {package ifneeded bar x}
show {package versions bar}
show {package versions nosuch}
show {package require bar 1}
show {set barloaded}
show {package require bar 2}
show {package forget bar}
show {package require bar}
show {package ifneeded d 1.0 {package provide d 1.0}}
show {package ifneeded d 1.1b1 {package provide d 1.1b1}}
show {package require d}
show {package forget d}
show {package prefer}
show {package prefer bogus}
show {package ifneeded d 1.0 {package provide d 1.0}}
show {package ifneeded d 1.1b1 {package provide d 1.1b1}}
show {package prefer latest}
show {package require d}
show {package prefer stable}
show {package ifneeded baz 1.0 {set x 1}}
show {package require baz}
show {package ifneeded b2 1.0 {error oops}}
show {package require b2}
show {package ifneeded c 1.0 {package provide c 2.0}}
show {package require c}
show {package ifneeded g 1.0 {package provide g 1.0; return 7}}
show {package require g}
show {package require g}
proc myunk {name args} {lappend ::unk $name $args; package provide $name 4.5}
show {package unknown myunk}
show {package unknown}
show {package require qqq 4}
show {package require zzz 5}
show {set unk}
show {package unknown {error unk}}
show {package require eee}
show {lmap p {Tcl b2 baz c d foo g qqq zzz bar nosuch} {expr {$p in [package names]}}}
show {package bogus}
show {package}
show {package vcompare 1}
show {package provide}
show {package versions}
show {package forget}
