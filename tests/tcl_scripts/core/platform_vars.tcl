# tcl_platform names this host as tclsh does (osVersion, user, machine from the system)
parray tcl_platform
set i [interp create -safe]
puts [lsort [interp eval $i {array names tcl_platform}]]
