# Index forms as Tcl 8.6 reads them (TclGetIntForIndex), the same text used
# again (rqs keeps an index's parse by its text): white space around a
# number but not before or right after end/e/en, N+M and end+N sums in a
# C int (wrapped), 32-bit wrap of each part, octal hints; lindex reading its
# one word as an index first, else as a list of indices
proc t {args} { if {[catch {uplevel 1 $args} r o]} {set r "ERR $r [dict get $o -errorcode]"}; puts "[list $args] -> <$r>" }
set l {a b c d e f}
foreach pass {1 2} {
    foreach i {0 1 end end-1 end+-1 end--1 0x2 " 1 " 0o3 0b1 2+1 3-1 -1 10 end-10 e en
            "end " " end" "e " "en " "end-1 " "end -1" "end- 1" "1 +1" "1+ 1" " 1+1 " e-1 en-1
            4294967295 4294967296 2147483648 -2147483649 0x7fffffff+1 2147483647+1
            -2147483648-1 end+2147483647 end-2147483648 end--2147483648 2147483647+2147483647
            -2147483648+-2147483648 4294967295+4294967295 end+0x10 08 end-08 1+08 x end-x
            {} {1 2} {end 0} 1.0 +1 --1 1e1 0x 9999999999999999999999 end-4294967297} {
        t lindex $l $i
        t lrange $l $i end
        t linsert $l $i X
        t lreplace $l $i $i Y
        t string index abcdef $i
        t string range abcdef 0 $i
    }
}
t lindex {{a b} {c d}} 1 end
t lindex {{a b} {c d}} {1 end-1}
t lindex {{a b} {c d}} {end end}
t lindex {a {b} c} 1 x
t lindex {a {b} c} {1 x}
t lindex "a \{" 0
t lindex "a \{" x
t lindex $l ""
t lindex $l {}
t lindex $l "end "
t lindex $l { end-1 }
t lindex
t lindex [list a "\{"] 1 0 x
t lindex [list a "\{"] 1 x
t lindex [list a "\{"] 1
t lindex {a b} 5 x
t lindex {a b} 5 0
t lindex {a {b c}} 1 5 end-x
t lindex {a b} [list " 1"]
t lindex {a b} " 1"
t lindex {a b} [list "end "]
t lindex {a b} [list 1 0]
t lindex {{a b} c} [list 0 1]
