# load and unload: rqs loads no C extension; each refusal has tclsh's message and error code
foreach c {{load} {load a b c d} {load /nonexistent/x.so} {load {} Foo} {load -bogus x} {load -- /tmp/nofile.so Foo} {load /etc/passwd} {load {} {}} {unload} {unload /nonexistent/x.so} {unload {} Foo} {unload -bogus x} {load x.so Foo nointerp} {unload -nocomplain /nonexistent/x.so} {load {} Foo {}} {load -gl /nonexistent/y.so} {load /etc} {load /dev/null} {load x.so} {unload {} {}} {unload x.so Foo nointerp} {load -- -x.so} {unload -keeplibrary -- /nonexistent/x.so}} {
   puts "$c => [catch $c m] [list $m] [list $::errorCode]"
}
interp create -safe s
puts [lsort [s hidden]]
puts [list [catch {s eval {load /nonexistent/x.so}} m] $m]
puts [list [catch {interp invokehidden s load /nonexistent/x.so} m] $m]
interp delete s
