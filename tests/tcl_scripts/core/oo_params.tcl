oo::class create C
foreach spec {{{}} {a::b} {{a b c}} {x(1)} "\{a" {a a}} {
    puts "[list $spec]: [catch {oo::define C method m $spec {}} r]:$r"
    puts "  ctor: [catch {oo::define C constructor $spec {}} r]:$r"
}
puts [catch {oo::define C method m {a args b} { list $a $args $b }; C create c; c m 1 2 3} r]:$r
puts [catch {c m} r]:$r
oo::define C method d {{a 1} b} { list $a $b }
puts [catch {c d} r]:$r
puts [catch {c d 5} r]:$r
puts [c d 5 6]
oo::class create C { method m {x} {} }; C create "a b"; puts [catch {"a b" m} r]:$r; puts [catch {"a b"} r]:$r; puts [catch {"a b" destroy 1} r]:$r
