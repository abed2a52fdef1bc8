# package require reads the pkgIndex.tcl files on auto_path (tclsh's tclPkgUnknown):
# a directory's own index, its subdirectories' indexes, $dir, ifneeded scripts, errors
close [file tempfile root]
file delete $root
# tclPkgUnknown logs an index's error with tclLog, the temporary directory's name in it
proc tclLog {msg} {puts "log: [string map [list $::root ROOT] $msg]"}
proc write {path text} {
    file mkdir [file dirname $path]
    set f [open $path w]; puts -nonewline $f $text; close $f
}
write $root/a/mypkg/pkgIndex.tcl {package ifneeded mypkg 1.2 [list source [file join $dir mypkg.tcl]]
}
write $root/a/mypkg/mypkg.tcl {package provide mypkg 1.2
namespace eval mypkg { proc hello {} { return hi } }
}
write $root/a/pkgIndex.tcl {package ifneeded top 0.5 [list set ::top_dir [file tail $dir]]\;[list package provide top 0.5]
}
write $root/a/two/pkgIndex.tcl {package ifneeded two 1.0 {package provide two 1.0}
package ifneeded two 2.1 {package provide two 2.1}
package ifneeded two 3.0b1 {package provide two 3.0b1}
}
write $root/a/bad/pkgIndex.tcl {error "index broken"}
write $root/a/old/pkgIndex.tcl {if {![package vsatisfies [package provide Tcl] 9]} {return}
package ifneeded old 1.0 {package provide old 1.0}
}
write $root/b/more/pkgIndex.tcl {package ifneeded more 4.4 {package provide more 4.4}
lappend ::auto_path [file join [file dirname [file dirname $dir]] c]
}
write $root/c/pkgIndex.tcl {package ifneeded added 7 {package provide added 7}
}
write $root/a/noprov/pkgIndex.tcl {package ifneeded noprov 1 {set x 1}
}

puts [catch {package require mypkg} e]:$e
lappend auto_path $root/a
puts [package require mypkg]
puts [mypkg::hello]
puts [package require top]:$top_dir
puts [package require two]
puts [lsort [package versions two]]
puts [catch {package require two 5} e]:$e
puts [catch {package require old} e]:$e
puts [catch {package require noprov} e]:$e:$::errorCode
puts [catch {package require more} e]:$e
lappend auto_path $root/b
puts [package require more]
puts [package require added]
puts [catch {package require nosuch 1.0} e]:$e:$::errorCode
puts [package require -exact two 2.1]
set auto_path [list]
puts [catch {package require gone} e]:$e
unset auto_path
puts [catch {package require gone2} e]:$e
file delete -force $root
