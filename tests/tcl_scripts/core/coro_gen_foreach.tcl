# foreach in a coroutine that runs as a generator (rqs.tcl.coroutine_gen):
# a yield in its body, break/continue, nesting, errors, against tclsh
proc items {l} { foreach x $l { yield $x }; return end }
coroutine c1 items {a b {c d} e}
puts "c1 [c1] [c1] [c1] [c1] [info commands c1]"
coroutine c0 items {}
puts "c0 [info commands c0]"

proc pairs {} {
    set out {}
    foreach a {1 2 3} {
        foreach b [list x y z] {
            if {$b eq "y"} { continue }
            if {$a == 3} { break }
            yield $a$b
        }
        lappend out $a
    }
    yield $out
    return [list done $a $b]
}
coroutine c2 pairs
for {set i 0} {$i < 5} {incr i} { lappend r [c2] }
puts "c2 $r [info commands c2]"

# the list is read once; the loop variable written by the body
proc once {} { set l {1 2 3}; foreach v $l { set l {}; set v [expr {$v * 10}]; yield "$v [llength $l]" } }
coroutine c3 once
puts "c3 [c3] [c3] [c3]"

# values sent in, a proc that cannot yield with its own foreach
proc total {l} { set s 0; foreach x $l { incr s $x }; return $s }
proc acc {} { set got {}; foreach k {1 2 3} { lappend got [yield $k] }; yield [total $got]; return $got }
coroutine c4 acc
puts "c4 [c4 10] [c4 20] [c4 30] [c4]"

# errors: a list that is none, a body error, an array as the loop variable
proc badlist {l} { yield start; foreach x $l { yield $x } }
coroutine c5 badlist "a \{b"
puts "c5 [catch {c5} m] $m"
puts $::errorInfo
proc badbody {} { foreach x {1 2 oops 4} { yield [expr {$x + 1}] } }
coroutine c6 badbody
puts "c6 [c6] [catch {c6} m] $m"
puts $::errorInfo
proc arrvar {} { set x(1) 1; yield; foreach x {1 2} { yield $x } }
coroutine c7 arrvar
puts "c7 [catch {c7} m] $m"
puts $::errorInfo

# a command of the list word redefined while suspended
proc fromlist {} { while 1 { foreach x [list p q] { yield $x } } }
coroutine c8 fromlist
puts "c8 [c8] [c8]"
rename list _list
proc list {args} { puts "my list $args"; _list {*}$args r }
puts "c8 [c8] [c8] [c8] [c8]"
rename list {}
rename _list list
