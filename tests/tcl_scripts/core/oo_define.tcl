# oo::define and oo::objdefine, both forms
oo::class create C
oo::define C method a {} { return a }
oo::define C {
    method b {x} { return "b$x" }
    method Priv {} { return priv }
    export Priv
    unexport a
}
C create c
puts [lsort [info class methods C]]
puts [lsort [info class methods C -private]]
puts [c Priv]
puts [catch {c a} r]:$r
oo::define C renamemethod b bb
puts [c bb 1]
puts [catch {c b 1} r]:$r
oo::define C deletemethod bb
puts [catch {c bb 1} r]:$r
puts [catch {oo::define C deletemethod nope} r]:$r
puts [catch {oo::define C renamemethod nope x} r]:$r
puts [catch {oo::define C renamemethod Priv a} r]:$r
oo::define C forward fw format %s-%s
puts [c fw x y]
puts [info class forward C fw]
oo::define C forward callme my Priv
puts [c callme]
oo::define C forward Fw2 string toupper
puts [catch {c Fw2 x} r]:$r
# redefinition resets the export rule of the name
oo::define C { method q {} { return q }; unexport q; method q {} { return q2 } }
puts [c q]
# object-level definitions
oo::objdefine c {
    method own {} { return "own [self]" }
    forward ofw lindex {a b c}
}
puts [c own]
puts [c ofw 1]
puts [info object methods c]
puts [lsort [info object methods c -all]]
oo::objdefine c deletemethod own
puts [catch {c own} r]:$r
oo::objdefine c unexport ofw
puts [catch {c ofw 1} r]:$r
oo::objdefine c export ofw
puts [c ofw 2]
oo::objdefine c renamemethod ofw ofw2
puts [c ofw2 0]
# self in oo::define: class-object methods
oo::define C self method make {} { return [my new] }
oo::define C self { method count {} { return [llength [info class instances [self]]] } }
C make
puts [C count]
puts [info object methods C]
# oo::objdefine class
oo::class create D { method who {} { return D } }
oo::objdefine c class D
puts [c who]
puts [info object class c]
puts [catch {oo::objdefine c class oo::class} r]:$r
# errors
puts [catch {oo::define} r]:$r
puts [catch {oo::define C} r]:$r
puts [catch {oo::define nope {}} r]:$r
puts [catch {oo::define c {}} r]:$r
puts [catch {oo::define C method} r]:$r
puts [catch {oo::define C {method}} r]:$r
puts [catch {oo::define C constructor} r]:$r
puts [catch {oo::define C destructor} r]:$r
puts [catch {oo::define C forward x} r]:$r
puts [catch {oo::define C export} r]:$r
puts [catch {oo::define C unexport} r]:$r
puts [catch {oo::define C deletemethod} r]:$r
puts [catch {oo::define C renamemethod a} r]:$r
puts [catch {oo::define C self} r]:$r
puts [catch {oo::define C nosuch} r]:$r
puts [catch {oo::define C {error inside}} r]:$r
puts $::errorInfo
puts [catch {oo::objdefine c {method}} r]:$r
puts [catch {oo::objdefine c constructor {} {}} r]:$r
puts [catch {oo::objdefine} r]:$r
puts [catch {oo::define C variable a::b} r]:$r
puts [catch {oo::define C variable a(b)} r]:$r
puts [catch {oo::define C mixin -foo} r]:$r
puts [catch {method x {} {}} r]:$r
puts [catch {::oo::define::method x {} {}} r]:$r
puts [catch {oo::define C superclass} r]:$r
puts [info class superclasses C]
puts [catch {oo::define oo::object superclass C} r]:$r
puts [namespace eval ::oo::define {namespace current}]
oo::class create E { unexport Priv; export pub }; set ::errorCode NONE
puts [catch {oo::define E renamemethod Priv m} r]:$r:$::errorCode
puts [catch {oo::define E deletemethod pub} r]:$r
puts [catch {oo::define E renamemethod m m} r]:$r:$::errorCode
puts [catch {oo::define E renamemethod nosuch m} r]:$r:$::errorCode
puts [catch {oo::define E deletemethod nosuch} r]:$r:$::errorCode
