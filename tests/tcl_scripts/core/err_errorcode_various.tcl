foreach s {{expr {1/0}} {set nope} {nocmd} {error x} {error x y {A B}} {incr nope2 a} {throw {P Q} z} {lindex {a b} x} {expr {"a"+1}}} {
    catch $s
    puts "$s -> $::errorCode"
}
