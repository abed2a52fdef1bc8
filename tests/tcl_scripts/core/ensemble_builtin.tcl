# the built-in ensembles are real ensembles: ::tcl::string::reverse and friends
proc show {script} {
    set r [catch {uplevel 1 $script} m o]
    puts "$script -> $r {$m}"
}
show {::tcl::string::reverse abc}
show {tcl::string::length hello}
show {::tcl::string::length}
show {::tcl::string::is integer 12}
show {::tcl::string::is}
set d {a 1}
show {::tcl::dict::incr d a 5}
show {::tcl::dict::lappend d b x y}
show {::tcl::dict::incr}
show {::tcl::info::exists d}
show {::tcl::namespace::current}
show {::tcl::array::exists d}
show {namespace ensemble exists string}
show {namespace ensemble exists ::dict}
show {namespace ensemble configure string -namespace}
show {namespace ensemble configure dict -prefixes}
show {namespace ensemble configure info -parameters}
show {lsort [dict keys [namespace ensemble configure string -map]]}
show {dict get [namespace ensemble configure dict -map] incr}
show {namespace ensemble configure info -namespace}
show {string foo}
show {dict}
show {namespace origin ::tcl::string::length}
# a built-in ensemble extended by its -map, as Tcl code does
proc ::tcl::string::shout {s} {return [string toupper $s]!}
namespace ensemble configure string -map [dict replace [namespace ensemble configure string -map] shout ::tcl::string::shout]
show {string shout hi}
show {string length abc}
show {string rev abc}
show {string le abc}
show {string bogus}
show {string is integer}
