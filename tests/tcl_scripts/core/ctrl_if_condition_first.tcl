# if tests each condition before it looks at the words after it (IfConditionCallback):
# a bad or failing condition is the error, not the missing script that follows it
proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t if {1 +}
t if {$undefinedvar}
t if {0}
t if {1}
t if {1} then
t if {0} then
t if {1} {set a 1} else
t if {0} {set a 1} else
t if {0} {set a 1} elseif
t if {0} {set a 1} elseif {1 +}
t if {1} {set a 1} elseif {1 +}
t if {0} {set a 1} elseif {1}
t if {1} {set a 1} elseif {1}
t if {1} {set a 1} bogus
t if {0} {set a 1} bogus
t if {0} {set a 1} {set b 2}
t if {0} {set a 1} {set b 2} x
t if {1} {set a 1} {set b 2} x
t if {0} {set a 1} else {set b 2} x
t if x {set a 1}
t if {0} {set a 1} elseif x {b}
t if
proc p1 {} {if {$undefin}}
proc p2 {} {if {1 +}}
proc p3 {} {if {0}}
proc p4 {} {if {0} {set a 1} elseif {1}}
proc p5 {} {if {1} {return a} elseif}
proc p6 {} {if {0} {return a} else {return b} x}
foreach p {p1 p2 p3 p4 p5 p6} { t $p }
