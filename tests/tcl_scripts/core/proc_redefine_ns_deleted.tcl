# a proc redefined while its old command's delete trace deletes the namespace goes into that namespace made again (Tcl_CreateObjCommand: TclEnsureNamespace; basic-15.2)
    proc deleter {ns args} {
        namespace delete $ns
    }
    namespace eval n {
        proc p {} {}
    }
    trace add command n::p delete [list [namespace which deleter] [namespace current]::n]
    puts [catch {proc n::p {} {}} m]$m
    puts [namespace exists n]
    puts [info commands n::*]
    puts [catch {namespace delete n} m]$m
    puts [catch {rename deleter {}} m]$m
namespace eval m { proc p {} {return one}; variable v 1 }
trace add command m::p delete {apply {args {namespace delete ::m}}}
proc m::p {} {return two}
puts [list [m::p] [info exists m::v] [namespace exists m]]
