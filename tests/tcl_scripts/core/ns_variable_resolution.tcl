set g global
namespace eval n {
    variable own mine
    proc p {} { variable own; global g; return "$own $g" }
}
puts [n::p]
namespace eval n { set g }
puts [info exists n::g]
namespace eval n { set fresh 1 }
puts [info exists n::fresh]
