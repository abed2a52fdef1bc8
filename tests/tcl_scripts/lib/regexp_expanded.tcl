set re {
    ^\s*            # leading space
    (\w+)           # key
    \s* = \s*       # separator
    ([^\#]*?)       # value
    \s*(?:\#.*)?$   # trailing comment
}
foreach line {"a = 1" "  name=Bob  # the name" "x =  spaced value " "bad line"} {
    if {[regexp -expanded $re $line -> k v]} {
        puts "<$k> <$v>"
    } else {
        puts "no match: $line"
    }
}
puts [regexp -expanded {a [ ] b} "a b"]
puts [regexp -expanded {a\ b} "a b"]
puts [regexp -expanded {a\#b} "a#b"]
