namespace eval n {
    variable v nsvalue
    proc show {} { variable v; return $v }
    set cb [namespace code show]
}
puts $n::cb
puts [eval $n::cb]
puts [namespace eval n { namespace code {set v} }]
