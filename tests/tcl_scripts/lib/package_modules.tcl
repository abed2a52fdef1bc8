# Tcl modules: package require finds NAME-VERSION.tm files on tcl::tm's paths (tclsh's
# tcl::tm::UnknownHandler, before tclPkgUnknown), a::b in the subdirectory a/
puts [package unknown]
close [file tempfile root]
file delete $root
proc write {path text} {
    file mkdir [file dirname $path]
    set f [open $path w]; puts -nonewline $f $text; close $f
}
write $root/mods/foo-1.2.tm {namespace eval foo { proc hi {} { return "foo [info script]" } }
}
write $root/mods/foo-1.10.tm {namespace eval foo { proc hi {} { return "foo ten" } }
}
write $root/mods/a/b-2.0.tm {proc ::ab {} { return ab }
}
write $root/mods/bad-x.tm {error never}
write $root/mods/noversion.tm {error never}
write $root/other/late-3.tm {set ::late 1}
puts [catch {package require foo} e]$e
tcl::tm::path add $root/mods
puts [expr {[lindex [tcl::tm::path list] 0] eq "$root/mods"}]
puts [package require foo]
puts [string map [list $root ROOT] [foo::hi]]
puts [package require a::b]:[ab]
puts [lsort [package versions foo]]
puts [string map [list $root ROOT] [package ifneeded foo 1.2]]
puts [catch {package require bad} e]$e
puts [catch {package require foo 2} e]$e
puts [catch {tcl::tm::path add $root} e][string map [list $root ROOT] $e]
puts [catch {tcl::tm::path add $root/mods/a} e][string map [list $root ROOT] $e]
tcl::tm::path remove $root/mods
puts [expr {"$root/mods" in [tcl::tm::path list]}]
tcl::tm::add $root/other
puts [package require late]:$late
puts [catch {tcl::tm::path foo} e]$e
file delete -force $root
