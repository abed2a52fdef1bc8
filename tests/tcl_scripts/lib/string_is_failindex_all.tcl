foreach c {alnum alpha ascii control boolean digit double entier false graph integer list lower print punct space true upper wideinteger wordchar xdigit} {
  set r {}
  foreach v {"" abc ABC a1 123 -12 " 12 " 1.5 1e3 0x1f 4294967296 "a b" "\{a" "\t" "!@" "_" yes off 0 1 "ab\n" nan .5 5. 077 08 1_0 "12x" "1.5e" "0x" "+" "-" "1e+" "a \{b c" "\{a\}b" "\"a\"b" "tru" "yesno"} {
    set x -
    set ok [string is $c -failindex x $v]
    lappend r "$ok:$x"
  }
  puts "$c $r"
}
