# string subcommands at their edges (indices, options, classes) against tclsh
proc show {script} { set r [catch {uplevel 1 $script} m]; puts "$script -> $r {$m}" }
foreach c {
 {string range abcdef 4294967295 end} {string range abcdef -1 2} {string range abcdef end-2 end+5} {string range abcdef 2 1}
 {string replace abcdef 1 2} {string replace abcdef 1 2 XY} {string replace abcdef 4 1 XY} {string replace abcdef -3 0 X} {string replace abcdef end end Z}
 {string repeat ab 3} {string repeat ab 0} {string repeat ab -1} {string repeat ab x}
 {string trim "  ab  "} {string trim xxabxx x} {string trimleft "  ab"} {string trimright ab.. .} {string trim abc {}}
 {string totitle "hello WORLD"} {string totitle hello 1 2} {string toupper hello 1 end-1} {string tolower HELLO 0 0} {string toupper hello 10 20}
 {string wordstart "hello world" 7} {string wordend "hello world" 1} {string wordstart abc -1} {string wordend abc 10}
 {string first ab xxabxxab 3} {string first ab xxabxxab end-2} {string last ab xxabxxab 5} {string last ab xxabxxab end}
 {string first {} abc} {string last {} abc} {string first a {}} 
 {string equal -length 2 abc abd} {string equal -nocase ABC abc} {string compare -length -1 abc abd} {string compare -nocase -length 2 ABc abd}
 {string compare a b c} {string equal -length} {string equal -foo a b}
 {string map {a b b c} abab} {string map -nocase {A x} aAa} {string map {a} abc} {string map {} abc} {string map {ab ba {} x} abab}
 {string match -nocase A* abc} {string match {[a-c]*} bz} {string match {\*} *} {string match -nocase {[A-Z]} m}
 {string index abc end} {string index abc end+1} {string index abc -1} {string index abc 1.5}
 {string length [string repeat a 5]} {string bytelength "\u00e9"} {string cat a b c} {string cat}
 {string is integer -strict {}} {string is integer { 12 }} {string is double 1e5} {string is boolean yes} {string is true on} {string is false nO}
 {string is wideinteger 9223372036854775808} {string is entier 9223372036854775808} {string is list {a {b}} } {string is list "a \{"}
 {string is digit -failindex fi 12a4} {set fi} {string is alpha -strict ""} {string is xdigit 0x1f} {string is space " \t"}
 {string is ascii "\u00e9"} {string is control "\x01"} {string is print "\x01"} {string is punct !} {string is graph " "} {string is wordchar a_1}
 {string reverse ""} {string reverse abc} {string range "" 0 end} {string trim}
} { show $c }
