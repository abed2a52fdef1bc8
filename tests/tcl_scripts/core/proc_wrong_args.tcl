proc p0 {} {}
proc p2 {a b} {}
proc pd {a {b 1}} {}
proc pa {a args} {}
proc pda {{a 1} args} {}
foreach c {{p0 1} {p2} {p2 1} {p2 1 2 3} {pd} {pd 1 2 3} {pa} {pda}} {
    catch $c m
    puts $m
}
catch {proc} m; puts $m
catch {proc x} m; puts $m
catch {proc x {{}} {}} m; puts $m
catch {proc x {{a b c}} {}} m; puts $m
