# namespace export/import/forget/code/which/qualifiers/tail/parent/children/delete against tclsh
proc show {script} { set r [catch {uplevel 1 $script} m]; puts "$script -> $r {$m}" }
namespace eval a { namespace export f* g; proc f1 {} {return f1}; proc f2 {} {}; proc g {} {}; proc h {} {} }
show {namespace eval a {namespace export}}
show {namespace eval a {namespace export -clear x y}; namespace eval a {namespace export}}
show {namespace eval a {namespace export -clear f* g}}
show {namespace eval b {namespace import ::a::*}; lsort [namespace eval b {namespace import}]}
show {namespace eval b {namespace import ::a::f1}}
show {namespace eval b {namespace import ::a::h}; info commands ::b::h}
show {namespace eval c {namespace import a::f1}; namespace origin c::f1}
show {namespace eval c {proc f2 {} {}; namespace import a::f2}}
show {namespace eval c {namespace import -force a::f2}; namespace origin c::f2}
show {namespace eval b {namespace forget ::a::f*}; lsort [namespace eval b {namespace import}]}
show {namespace eval b {namespace forget g}; namespace eval b {namespace import}}
show {namespace eval b {namespace import ::nosuch::*}}
show {namespace eval b {namespace import nons}}
show {namespace eval b {namespace import ::b::*}}
show {namespace forget ::nosuch::x}
show {namespace code {a b}}
show {namespace eval a {namespace code {a b}}}
show {namespace eval a {namespace code [namespace code x]}}
show {namespace which -command f1}
show {namespace eval a {namespace which -command f1}}
show {namespace eval a {namespace which f1}}
show {namespace which -variable nosuch}
show {namespace which -foo x}
show {namespace which -command -variable x}
show {namespace qualifiers ::a::b::c}
show {namespace qualifiers a:::b}
show {namespace qualifiers :::a}
show {namespace tail a:::b}
show {namespace tail ::}
show {namespace qualifiers ::}
show {namespace parent ::}
show {namespace parent a}
show {namespace exists ::a}
show {namespace exists {}}
show {namespace children :: a*}
show {namespace children a}
show {namespace delete}
show {namespace delete ::a ::nosuch}
show {namespace exists ::a}
show {namespace inscope :: {list x} y z}
show {namespace eval q {variable v 1}; namespace eval q {info vars v*}}
show {namespace eval q {namespace current}}
show {namespace eval q::r::s {namespace parent}}
show {namespace eval q x y z}
show {namespace origin set}
show {namespace origin ::nosuch}
