# namespace ensemble create/configure/exists and the dispatch of user ensembles
proc show {script} {
    set r [catch {uplevel 1 $script} m o]
    puts "$script -> $r {$m} [expr {$r == 1 ? [dict get $o -errorcode] : {}}]"
}
namespace eval ns {
    namespace export x*
    proc x1 {args} {list 1 $args}
    proc x2 {a b} {list 2 $a $b}
    proc hidden {} {return h}
    namespace ensemble create
}
show {ns x1 a b}
show {ns x2 p q}
show {ns x}
show {ns hidden}
show {ns}
show {ns x2}
show {ns x2 a b c}
show {namespace ensemble exists ns}
show {namespace ensemble exists set}
show {namespace ensemble exists nosuch}
show {namespace ensemble configure ns}
show {namespace ensemble configure ns -prefixes 0}
show {ns x1}
show {ns x}
show {namespace ensemble configure ns -prefixes 1 -map {a x1 b {x2 curried}}}
show {namespace ensemble configure ns -map}
show {ns a}
show {ns b z}
show {ns b}
show {ns c}
show {namespace ensemble configure ns -subcommands {a x2} -map {a x1}}
show {ns a 1}
show {ns x2 1 2}
show {ns b}
show {namespace ensemble configure ns -parameters {p1}}
show {namespace ensemble configure ns -subcommands {} -map {}}
show {ns P x1 more}
show {ns}
show {ns P}
show {namespace ensemble configure ns -namespace ::x}
show {namespace ensemble configure ns -bogus 1}
show {namespace ensemble configure ns -map {a {}}}
show {namespace ensemble configure ns -map x}
show {namespace ensemble configure ns -prefixes maybe}
show {namespace ensemble configure ns -map}
show {namespace ensemble configure set}
show {namespace ensemble configure nosuch}
show {namespace ensemble configure}
show {namespace ensemble configure ns -map a b}
show {namespace ensemble create odd}
show {namespace ensemble create -bogus 1}
show {namespace ensemble bogus}
show {namespace ensemble}
show {namespace ensemble exists}
show {namespace ens cre -command ::e2 -map {len {::string length} up {::string toupper}}}
show {e2 len hello}
show {e2 u hello}
show {e2 l}
show {e2 len}
namespace eval empty {namespace ensemble create}
show {empty anything}
show {rename ns renamed}
show {renamed x1 ok}
show {namespace delete ns}
show {info commands renamed}
namespace eval q {
    namespace export *
    proc one {} {return [namespace current]}
    namespace ensemble create -command ::qq
}
show {qq one}
show {namespace ensemble configure qq -namespace}
namespace eval imp {namespace import ::q::*}
show {namespace ensemble exists imp::one}
namespace delete q
show {info commands qq}
# the subcommands follow the namespace's commands and exports as they change
namespace eval cc {namespace export a*; proc a1 {} {return 1}; namespace ensemble create}
show {cc a}
proc cc::a2 {} {return 2}
show {cc a}
show {cc a2}
namespace eval cc {namespace export -clear b*}
show {cc a1}
proc cc::b {} {return b}
show {cc b}
rename cc::b {}
show {cc b}
namespace eval cc {namespace export a1}
show {cc a}
namespace ensemble configure cc -map {z ::cc::a2}
show {cc a1}
show {cc z}
