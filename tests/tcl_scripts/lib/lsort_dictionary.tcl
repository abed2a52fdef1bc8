proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t lsort -dictionary {x10 x9 x100 x1}
t lsort -dictionary {a A b B aa AA}
t lsort -dictionary {file1.txt file10.txt file2.txt File3.txt}
t lsort -dictionary {01 1 001 10}
t lsort -dictionary {a01b a1b a001b}
t lsort -dictionary {1.10 1.9 1.1}
t lsort -dictionary {-5 -10 5 10}
t lsort -dictionary {{} a {}}
t lsort -dictionary -decreasing {x2 x10 x1}
t lsort -dictionary -unique {a1 a01 A1}
